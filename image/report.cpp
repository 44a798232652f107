#include "image/report.h"

#include <sstream>
#include <system_error>

#include "base/output_file.h"

namespace opensim::image {

namespace {

namespace fs = std::filesystem;

// Writes the PNG beside the page and returns an <img> embedding the same bytes.
std::string figure(const fs::path& dir, const std::string& file, const Image& img,
                   const std::string& caption) {
  const std::string png = encodePng(img, (dir / file).string());
  writePngBytes(dir / file, png);
  return "<figure><img alt=\"" + escapeHtml(caption) + "\" src=\"data:image/png;base64," +
         base64(png) + "\"><figcaption>" + escapeHtml(caption) + " (<a href=\"" + escapeHtml(file) +
         "\">" + escapeHtml(file) + "</a>)</figcaption></figure>";
}

std::string fileStem(const std::string& name) {
  std::string s;
  for (char c : name) s += c == '/' || c == '\\' ? std::string("__") : std::string(1, c);
  const size_t dot = s.rfind('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

std::string figures(const CompareResult& r) {
  std::ostringstream t;
  t.precision(5);
  t << "<table><tr><th>verdict</th><td class=\"" << toString(r.verdict) << "\">"
    << toString(r.verdict) << " (" << toString(r.decidedBy) << " tier)</td></tr>"
    << "<tr><th>size</th><td>" << r.width << " x " << r.height << "</td></tr>"
    << "<tr><th>max error</th><td>" << r.maxError << " at (" << r.maxX << ", " << r.maxY
    << ") channel "
    << "RGBA"[r.maxChannel] << "</td></tr>"
    << "<tr><th>mean / RMS error</th><td>" << r.meanError << " / " << r.rmsError << "</td></tr>"
    << "<tr><th>PSNR</th><td>" << r.psnr << " dB</td></tr>"
    << "<tr><th>pixels over fail</th><td>" << r.pixelsOverFail << " (" << r.percentOverFail
    << "%)</td></tr>";
  if (r.metric != Metric::Pixel) {
    t << "<tr><th>" << toString(r.metric) << " mean</th><td>" << r.perceptual << "</td></tr>"
      << "<tr><th>worst perceptual error</th><td>" << r.perceptualMax << "</td></tr>"
      << "<tr><th>pixels over " << r.perceptualThreshold << " in both tiers</th><td>"
      << r.pixelsOverPerceptual << " (" << r.percentOverPerceptual << "%)</td></tr>";
  }
  t << "</table>";
  return t.str();
}

}  // namespace

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t left = bytes.size() - i;
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (left > 1) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (left > 2) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += left > 1 ? digits[(v >> 6) & 63] : '=';
    out += left > 2 ? digits[v & 63] : '=';
  }
  return out;
}

fs::path writeReport(const fs::path& dir, const std::vector<ReportItem>& items,
                     const ReportOptions& options) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec))
    throw ImageError(dir.string() + ": cannot create the report folder");
  std::ostringstream html;
  html
      << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << escapeHtml(options.title)
      << "</title><style>body{font-family:sans-serif;margin:1em}"
         "section{border-top:1px solid #ccc;padding:.5em 0}"
         ".row{display:flex;flex-wrap:wrap;gap:8px}figure{margin:0}"
         "img{image-rendering:pixelated;min-width:320px;max-width:100%;border:1px solid #888}"
         "table{border-collapse:collapse}th,td{text-align:left;padding:1px 8px}"
         ".fail{color:#b00;font-weight:bold}.pass,.identical{color:#070}</style></head><body>\n<h1>"
      << escapeHtml(options.title) << "</h1>\n";
  for (const ReportItem& item : items) {
    html << "<section><h2>" << escapeHtml(item.name) << "</h2>\n";
    if (!item.note.empty()) html << "<p>" << escapeHtml(item.note) << "</p>\n";
    if (item.result)
      html << "<p>" << escapeHtml(item.result->summary()) << "</p>" << figures(*item.result)
           << "\n";
    const bool identical = item.result && item.result->verdict == Verdict::Identical;
    const std::string stem = fileStem(item.name);
    html << "<div class=\"row\">";
    if (item.expected && !identical)
      html << figure(dir, stem + ".expected.png", *item.expected, "expected");
    if (item.actual && !identical)
      html << figure(dir, stem + ".actual.png", *item.actual, "actual");
    if (item.result && item.expected && item.actual && !identical) {
      html << figure(dir, stem + ".diff.png",
                     diffImage(*item.expected, *item.actual, options.amplify),
                     "difference x" + std::to_string(static_cast<int>(options.amplify)));
      const Metric m = item.result->metric;
      if (options.perceptualPanel && m != Metric::Pixel) {
        const std::string tag = m == Metric::FLIP ? "flip" : "ssim";
        html << figure(
            dir, stem + "." + tag + ".png",
            perceptualImage(*item.expected, *item.actual, m, options.flipPixelsPerDegree),
            m == Metric::FLIP ? "FLIP error" : "DSSIM");
      }
    }
    html << "</div></section>\n";
  }
  html << "</body></html>\n";
  const fs::path page = dir / "index.html";
  try {
    base::writeFileAtomic(page, html.str());
  } catch (const base::OutputError& e) {
    throw ImageError(e.what());
  }
  return page;
}

}  // namespace opensim::image
