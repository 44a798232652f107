#include "app/compare_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <system_error>

#include "app/cli_numbers.h"
#include "image/compare_folders.h"
#include "image/report.h"

namespace opensim::demos {

namespace {

namespace fs = std::filesystem;
using namespace opensim::image;

constexpr int kMatch = 0, kDiffer = 1, kError = 2;

std::string verdictWord(const CompareResult& r) {
  return r.passed() ? "PASS" : "FAIL";
}

nlohmann::json resultJson(const CompareResult& r) {
  return {{"passed", r.passed()},
          {"verdict", toString(r.verdict)},
          {"decided_by", toString(r.decidedBy)},
          {"metric", toString(r.metric)},
          {"width", r.width},
          {"height", r.height},
          {"max_error", r.maxError},
          {"mean_error", r.meanError},
          {"rms_error", r.rmsError},
          {"pixels_over_fail", r.pixelsOverFail},
          {"percent_over_fail", r.percentOverFail},
          {"summary", r.summary()}};
}

const char* statusName(FolderEntry::Status s) {
  switch (s) {
    case FolderEntry::Status::Compared:
      return "compared";
    case FolderEntry::Status::MissingInActual:
      return "missing";
    case FolderEntry::Status::ExtraInActual:
      return "extra";
    case FolderEntry::Status::Error:
      return "error";
  }
  return "error";
}

int comparePair(const CompareCommandArgs& args, std::ostream& out, std::ostream& err) {
  Image expected, actual;
  try {
    expected = loadImage(args.expected);
    actual = loadImage(args.actual);
  } catch (const ImageError& e) {
    err << "opensim: compare: " << e.what() << "\n";
    return kError;
  }
  CompareResult r;
  try {
    r = compareImages(expected, actual, args.options);
  } catch (const CompareError& e) {
    err << "opensim: compare: " << args.expected << " vs " << args.actual << ": " << e.what()
        << "\n";
    return kError;
  }
  if (args.json) {
    nlohmann::json j = resultJson(r);
    j["expected"] = args.expected;
    j["actual"] = args.actual;
    j["exit_code"] = r.passed() ? kMatch : kDiffer;
    out << j.dump(2) << "\n";
  } else if (!args.quiet || !r.passed()) {
    out << verdictWord(r) << " " << args.actual << ": " << r.summary() << "\n";
  }
  if (!args.diffPath.empty()) {
    writePngAtomic(args.diffPath, diffImage(expected, actual, args.amplify));
    if (!args.quiet && !args.json) out << "difference image: " << args.diffPath << "\n";
  }
  if (!args.reportDir.empty()) {
    ReportItem item{fs::path(args.actual).filename().string(), &expected, &actual, r,
                    "expected " + args.expected + ", actual " + args.actual};
    const fs::path page =
        writeReport(args.reportDir, {item},
                    {"opensim compare", args.amplify, true, args.options.flipPixelsPerDegree});
    if (!args.json) out << "report: " << page.string() << "\n";
  }
  return r.passed() ? kMatch : kDiffer;
}

void printEntry(const FolderEntry& e, bool quiet, std::ostream& out, std::ostream& err) {
  switch (e.status) {
    case FolderEntry::Status::Compared:
      if (!quiet || !e.matched()) {
        out << verdictWord(*e.result) << " " << e.name;
        if (e.alternates > 1) out << " (against " << e.expected.filename().string() << ")";
        out << ": " << e.result->summary() << "\n";
      }
      break;
    case FolderEntry::Status::MissingInActual:
      out << "MISSING " << e.name << ": in the expected folder only\n";
      break;
    case FolderEntry::Status::ExtraInActual:
      out << "EXTRA " << e.name << ": in the actual folder only\n";
      break;
    case FolderEntry::Status::Error:
      err << "opensim: compare: " << e.name << ": " << e.error << "\n";
      break;
  }
}

// Difference images and the report for the entries that were compared and not identical.
void writeFolderOutputs(const CompareCommandArgs& args, const FolderComparison& fc,
                        std::ostream& out) {
  std::vector<std::pair<Image, Image>> images;
  images.reserve(fc.entries.size());  // ReportItem points into it: no reallocation
  std::vector<ReportItem> items;
  for (const FolderEntry& e : fc.entries) {
    ReportItem item{e.name, nullptr, nullptr, e.result, {}};
    if (e.status == FolderEntry::Status::Compared && e.result->verdict != Verdict::Identical) {
      images.emplace_back(loadImage(e.expected), loadImage(e.actual));
      item.expected = &images.back().first;
      item.actual = &images.back().second;
      if (!args.diffPath.empty()) {
        const fs::path p = fs::path(args.diffPath) / e.name;
        std::error_code ec;
        fs::create_directories(p.parent_path(), ec);
        writePngAtomic(p, diffImage(*item.expected, *item.actual, args.amplify));
      }
    }
    if (e.alternates > 1) item.note = "compared against " + e.expected.filename().string();
    if (e.status == FolderEntry::Status::MissingInActual)
      item.note = "missing from the actual folder";
    if (e.status == FolderEntry::Status::ExtraInActual) item.note = "not in the expected folder";
    if (e.status == FolderEntry::Status::Error) item.note = "error: " + e.error;
    items.push_back(item);
  }
  if (!args.diffPath.empty() && !args.quiet && !args.json)
    out << "difference images: " << args.diffPath << "\n";
  if (!args.reportDir.empty()) {
    const fs::path page = writeReport(args.reportDir, items,
                                      {"opensim compare " + args.expected + " " + args.actual,
                                       args.amplify, true, args.options.flipPixelsPerDegree});
    if (!args.json) out << "report: " << page.string() << "\n";
  }
}

int compareFolderPair(const CompareCommandArgs& args, std::ostream& out, std::ostream& err) {
  const FolderComparison fc = compareFolders(args.expected, args.actual, args.options);
  if (fc.entries.empty()) {
    err << "opensim: compare: no images in " << args.expected << " or " << args.actual
        << ": nothing to compare\n";
    return kError;
  }
  if (!args.json)
    for (const FolderEntry& e : fc.entries) printEntry(e, args.quiet, out, err);
  writeFolderOutputs(args, fc, out);
  if (args.json) {
    nlohmann::json entries = nlohmann::json::array();
    for (const FolderEntry& e : fc.entries) {
      nlohmann::json j{{"name", e.name}, {"status", statusName(e.status)}};
      if (e.result) j["result"] = resultJson(*e.result);
      if (!e.error.empty()) j["error"] = e.error;
      entries.push_back(j);
    }
    out << nlohmann::json{{"expected", args.expected},
                          {"actual", args.actual},
                          {"entries", entries},
                          {"summary", fc.summary()},
                          {"exit_code", fc.exitCode()}}
               .dump(2)
        << "\n";
  } else {
    out << fc.summary() << "\n";
  }
  return fc.exitCode();
}

}  // namespace

int runCompare(const CompareCommandArgs& args, std::ostream& out, std::ostream& err) {
  try {
    validate(args.options);
    std::error_code ec;
    for (const std::string& p : {args.expected, args.actual}) {
      if (!fs::exists(p, ec)) {
        err << "opensim: compare: " << p << ": no such file or folder\n";
        return kError;
      }
    }
    const bool dirE = fs::is_directory(args.expected, ec), dirA = fs::is_directory(args.actual, ec);
    if (dirE != dirA) {
      err << "opensim: compare: " << (dirE ? args.expected : args.actual) << " is a folder but "
          << (dirE ? args.actual : args.expected)
          << " is not: give two image files or two folders\n";
      return kError;
    }
    return dirE ? compareFolderPair(args, out, err) : comparePair(args, out, err);
  } catch (const std::exception& e) {  // unwritable outputs, bad options
    err << "opensim: compare: " << e.what() << "\n";
    return kError;
  }
}

int runCompare(const CompareCommandArgs& args) {
  return runCompare(args, std::cout, std::cerr);
}

void addCompareCommand(CLI::App& app, std::function<void(int)> setExit) {
  auto args = std::make_shared<CompareCommandArgs>();
  auto metric = std::make_shared<std::string>("pixel");
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare two images, or two folders of images paired by name, in tiers: identical bytes; "
      "idiff's -fail/-failpercent/-hardfail rule; optionally a perceptual tier (SSIM or FLIP) "
      "for pixels over the threshold. Exit 0 if they match, 1 if they differ, 2 on error.");
  cmd->add_option("EXPECTED", args->expected, "Expected image (or folder), e.g. the golden")
      ->required();
  cmd->add_option("ACTUAL", args->actual, "Actual image (or folder)")->required();
  auto& o = args->options;
  cmd->add_option("--fail", o.fail, "A pixel fails when a channel differs by more (0-1)")
      ->capture_default_str()
      ->check(numberIn(0, HUGE_VAL));
  cmd->add_option("--failpercent", o.failPercent, "Percentage of pixels allowed to fail")
      ->capture_default_str()
      ->check(numberIn(0, 100));
  cmd->add_option("--hardfail", o.hardFail, "Fail if any channel differs by more than this")
      ->check(numberIn(0, HUGE_VAL));
  cmd->add_option("--allowfailures", o.allowFailures,
                  "This many pixels may fail by any amount (overrides --hardfail)")
      ->check(numberIn(0, 1e15, true));
  cmd->add_option("--warn", o.warn, "Warning threshold (reported, never fails)")
      ->capture_default_str()
      ->check(numberIn(0, HUGE_VAL));
  cmd->add_option("--warnpercent", o.warnPercent, "Percentage of pixels allowed over --warn")
      ->check(numberIn(0, 100));
  cmd->add_option("--hardwarn", o.hardWarn, "Warn if any channel differs by more than this")
      ->check(numberIn(0, HUGE_VAL));
  cmd->add_option("--metric", *metric, "Perceptual tier: pixel (none), ssim or flip")
      ->capture_default_str()
      ->check(CLI::IsMember({"pixel", "ssim", "flip"}, CLI::ignore_case));
  cmd->add_option("--threshold", o.perceptualThreshold,
                  "Per-pixel FLIP error or DSSIM a failing pixel may still have (default: "
                  "0.10 for flip, one just-noticeable colour step; 0.05 for ssim)")
      ->check(numberIn(0, HUGE_VAL));
  cmd->add_option("--ppd", o.flipPixelsPerDegree, "FLIP viewing condition, pixels per degree")
      ->capture_default_str()
      ->check(numberIn(0.01, std::floor(flipMaxPixelsPerDegree())));
  cmd->add_option("--diff", args->diffPath,
                  "Write the amplified difference image here (a folder for folders)");
  cmd->add_option("--report", args->reportDir, "Write a self-contained HTML report into DIR");
  cmd->add_option("--amplify", args->amplify, "Gain of the difference image")
      ->capture_default_str()
      ->check(numberIn(0.001, 1e6));
  cmd->add_flag("-q,--quiet", args->quiet, "Print only what differs");
  cmd->add_flag("--json", args->json, "Print the result as JSON");
  cmd->callback([args, metric, setExit] {
    args->options.metric = parseMetric(*metric);
    setExit(runCompare(*args));
  });
}

}  // namespace opensim::demos
