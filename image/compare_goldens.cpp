#include "image/compare_goldens.h"

#include <algorithm>
#include <set>
#include <system_error>

#include "image/report.h"

namespace opensim::image {
namespace fs = std::filesystem;

namespace {

// Subfolders holding at least one PNG (a goldens folder also has thresholds.txt and
// state_hashes.txt; a renders folder may hold other things).
std::set<std::string> demoFolders(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ImageError(dir.string() + ": not a folder");
  std::set<std::string> names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_directory(ec) || it->path().filename().string().front() == '.') continue;
    for (fs::directory_iterator f(it->path(), ec), fend; !ec && f != fend; f.increment(ec))
      if (f->path().extension() == ".png") {
        names.insert(it->path().filename().string());
        break;
      }
  }
  if (ec) throw ImageError(dir.string() + ": cannot list the folder: " + ec.message());
  return names;
}

std::string attr(const std::string& text) {
  return escapeHtml(text);  // also escapes both quotes: valid in XML attributes
}

const char* stillFailure(const FolderEntry& e) {
  switch (e.status) {
    case FolderEntry::Status::MissingInActual:
      return "missing from the renders";
    case FolderEntry::Status::ExtraInActual:
      return "not in the goldens";
    default:
      return nullptr;
  }
}

}  // namespace

int GoldenComparison::failed() const {
  return int(std::count_if(demos.begin(), demos.end(),
                           [](const GoldenDemoResult& d) { return !d.passed(); }));
}

int GoldenComparison::exitCode() const {
  if (std::any_of(demos.begin(), demos.end(), [](const auto& d) { return d.error(); })) return 2;
  return failed() ? 1 : 0;
}

std::string GoldenComparison::summary() const {
  return std::to_string(demos.size()) + " demos: " + std::to_string(demos.size() - failed()) +
         " pass, " + std::to_string(failed()) + " fail";
}

GoldenComparison compareGoldens(const fs::path& goldens, const fs::path& renders) {
  const ThresholdsFile thresholds = ThresholdsFile::read(goldens / "thresholds.txt");
  GoldenComparison out{goldens, renders, {}};
  const std::set<std::string> expected = demoFolders(goldens), actual = demoFolders(renders);
  std::set<std::string> all = expected;
  all.insert(actual.begin(), actual.end());
  for (const std::string& demo : all) {
    GoldenDemoResult r;
    r.demo = demo;
    r.options = thresholds.settingsFor(demo).compare;
    if (!actual.count(demo)) {
      r.missingFolder = (renders / demo).string();
    } else if (!expected.count(demo)) {
      r.extraFolder = (renders / demo).string();
    } else {
      r.stills = compareFolders(goldens / demo, renders / demo, r.options);
      for (const FolderEntry& e : r.stills.entries)
        if (e.status == FolderEntry::Status::Compared && isBlankOrUniform(loadImage(e.actual)))
          r.blank.push_back(e.name);
    }
    out.demos.push_back(std::move(r));
  }
  return out;
}

std::string junitXml(const GoldenComparison& c) {
  int tests = 0, failures = 0, errors = 0;
  std::string suites;
  for (const GoldenDemoResult& d : c.demos) {
    int dTests = 0, dFailures = 0, dErrors = 0;
    std::string cases;
    const auto testcase = [&](const std::string& name, const std::string& failure,
                              const std::string& error, const std::string& output) {
      ++dTests;
      cases +=
          "    <testcase classname=\"golden." + attr(d.demo) + "\" name=\"" + attr(name) + "\"";
      if (failure.empty() && error.empty() && output.empty()) {
        cases += "/>\n";
        return;
      }
      cases += ">\n";
      if (!failure.empty()) {
        ++dFailures;
        cases += "      <failure message=\"" + attr(failure) + "\"/>\n";
      }
      if (!error.empty()) {
        ++dErrors;
        cases += "      <error message=\"" + attr(error) + "\"/>\n";
      }
      if (!output.empty()) cases += "      <system-out>" + attr(output) + "</system-out>\n";
      cases += "    </testcase>\n";
    };
    if (!d.missingFolder.empty())
      testcase(d.demo, "no rendered stills: " + d.missingFolder, "", "");
    if (!d.extraFolder.empty()) testcase(d.demo, "no goldens for " + d.extraFolder, "", "");
    for (const FolderEntry& e : d.stills.entries) {
      const bool blank = std::count(d.blank.begin(), d.blank.end(), e.name) > 0;
      std::string failure = stillFailure(e) ? stillFailure(e) : "";
      if (e.result && !e.result->passed()) failure = e.result->summary();
      if (blank) failure = "the render is blank or uniform: never a pass";
      testcase(e.name, failure, e.error, e.result ? e.result->summary() : "");
    }
    tests += dTests;
    failures += dFailures;
    errors += dErrors;
    suites += "  <testsuite name=\"golden." + attr(d.demo) + "\" tests=\"" +
              std::to_string(dTests) + "\" failures=\"" + std::to_string(dFailures) +
              "\" errors=\"" + std::to_string(dErrors) + "\">\n" + cases + "  </testsuite>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"opensim compare "
         "--goldens " +
         attr(c.goldens.string()) + " " + attr(c.renders.string()) + "\" tests=\"" +
         std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
         std::to_string(errors) + "\">\n" + suites + "</testsuites>\n";
}

}  // namespace opensim::image
