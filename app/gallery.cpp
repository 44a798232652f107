#include "app/gallery.h"

#include <cmark-gfm/cmark-gfm-extension_api.h>  // includes cmark-gfm.h
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "app/catalogue.h"
#include "app/run_record.h"
#include "base/output_file.h"
#include "demos/demo.h"
#include "image/report.h"

extern "C" void cmark_gfm_core_extensions_ensure_registered(void);  // libcmark-gfm-extensions

#ifndef OPENSIM_KATEX_DIR
#define OPENSIM_KATEX_DIR "/usr/share/javascript/katex"
#endif

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {

std::string unescape(std::string s) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += std::strlen(to))
      s.replace(at, std::strlen(from), to);
  }
  return s;
}

std::string markdownToHtml(const std::string& markdown) {
  cmark_gfm_core_extensions_ensure_registered();
  cmark_parser* parser = cmark_parser_new(CMARK_OPT_DEFAULT);
  for (const char* name : {"table", "strikethrough", "autolink"}) {
    if (cmark_syntax_extension* ext = cmark_find_syntax_extension(name))
      cmark_parser_attach_syntax_extension(parser, ext);
  }
  cmark_parser_feed(parser, markdown.data(), markdown.size());
  cmark_node* doc = cmark_parser_finish(parser);
  char* html =
      cmark_render_html(doc, CMARK_OPT_DEFAULT, cmark_parser_get_syntax_extensions(parser));
  std::string out = html ? html : "";
  std::free(html);
  cmark_node_free(doc);
  cmark_parser_free(parser);
  return out;
}

// TeX for one plain-text equation line of the notes: wide gaps become quads, the prose
// characters TeX would misread are escaped (^ and _ stay: powers and subscripts).
std::string equationTex(const std::string& text) {
  std::string tex;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' && i + 1 < text.size() && text[i + 1] == ' ') {
      while (i + 1 < text.size() && text[i + 1] == ' ') ++i;
      tex += "\\qquad ";
    } else if (std::strchr("#%&${}~\\", c)) {
      tex += std::string("\\") + (c == '\\' ? "backslash " : std::string(1, c));
    } else {
      tex += c;
    }
  }
  return tex;
}

bool isEquationBlock(const std::string& code) {
  std::istringstream lines(code);
  bool any = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("opensim", 0) == 0 || line.find("--") != std::string::npos) return false;
    any = any || line.find('=') != std::string::npos;
  }
  return any;
}

}  // namespace

std::string notesToHtml(const std::string& markdown) {
  // Protect $$...$$ and $...$ from Markdown (underscores, backslashes), then put them back.
  std::vector<std::pair<std::string, bool>> math;
  std::string text;
  static const std::regex mathSpan(R"(\$\$([^$]+)\$\$|\$([^$\n]+)\$)");
  auto last = markdown.cbegin();
  for (std::sregex_iterator it(markdown.begin(), markdown.end(), mathSpan), end; it != end; ++it) {
    text.append(last, (*it)[0].first);
    const bool display = (*it)[1].matched;
    math.emplace_back(display ? (*it)[1].str() : (*it)[2].str(), display);
    text += "OPENSIMMATH" + std::to_string(math.size() - 1) + "X";
    last = (*it)[0].second;
  }
  text.append(last, markdown.cend());
  std::string html = markdownToHtml(text);
  for (size_t i = 0; i < math.size(); ++i) {
    const std::string tag = math[i].second ? "div" : "span";
    const std::string cls = math[i].second ? "math display" : "math";
    const std::string mark = "OPENSIMMATH" + std::to_string(i) + "X";
    html.replace(html.find(mark), mark.size(),
                 "<" + tag + " class=\"" + cls + "\">" + image::escapeHtml(math[i].first) + "</" +
                     tag + ">");
  }
  // Indented equation blocks: typeset, one line under the other.
  static const std::regex codeBlock(R"(<pre><code>([\s\S]*?)</code></pre>)");
  std::string out;
  last = html.cbegin();
  for (std::sregex_iterator it(html.begin(), html.end(), codeBlock), end; it != end; ++it) {
    out.append(last, (*it)[0].first);
    const std::string code = unescape((*it)[1].str());
    if (isEquationBlock(code)) {
      std::string tex;
      std::istringstream lines(code);
      for (std::string line; std::getline(lines, line);) {
        if (!line.empty()) tex += (tex.empty() ? "" : " \\\\ ") + equationTex(line);
      }
      out += "<div class=\"math display\">\\begin{gathered}" + image::escapeHtml(tex) +
             "\\end{gathered}</div>";
    } else {
      out += (*it)[0].str();
    }
    last = (*it)[0].second;
  }
  out.append(last, html.cend());
  return out;
}

namespace {

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The notes, with links into the source docs made absolute (they work wherever the page is)
// and the notes' own pictures left out (the page shows this run's stills).
std::string notesFor(const std::string& scene) {
  const fs::path docs = locateDataFolder("docs", "OPENSIM_DOCS", "demos") / "demos";
  const fs::path file = docs / (scene + ".md");
  if (!fs::exists(file)) return "";
  std::string html = notesToHtml(readFile(file));
  html = std::regex_replace(html, std::regex(R"(<p><img [^>]*></p>\n?)"), "");
  static const std::regex relative(R"re(href="(?!https?:|#|/)([^"]*)")re");
  std::string out;
  auto last = html.cbegin();
  for (std::sregex_iterator it(html.begin(), html.end(), relative), end; it != end; ++it) {
    out.append(last, (*it)[0].first);
    out += "href=\"file://" + fs::weakly_canonical(docs / (*it)[1].str()).string() + "\"";
    last = (*it)[0].second;
  }
  out.append(last, html.cend());
  return out;
}

void copyKatex(const fs::path& root) {
  const fs::path from = OPENSIM_KATEX_DIR, to = root / "katex";
  if (fs::exists(to / "katex.min.js")) return;
  if (!fs::exists(from / "katex.min.js")) {
    throw std::runtime_error(from.string() + ": KaTeX not found (install libjs-katex)");
  }
  const fs::path tmp = root / (".katex.tmp" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp / "fonts");
  fs::copy_file(from / "katex.min.js", tmp / "katex.min.js");
  fs::copy_file(from / "katex.min.css", tmp / "katex.min.css");
  for (const auto& f : fs::directory_iterator(from / "fonts")) {
    if (f.path().extension() == ".woff2" || f.path().extension() == ".woff")
      fs::copy_file(f.path(), tmp / "fonts" / f.path().filename());
  }
  std::error_code ec;
  fs::rename(tmp, to, ec);  // another render may have copied it first: keep theirs
  if (ec) fs::remove_all(tmp);
}

std::string runHtml(const RunRecord& r, const std::string& folder, const fs::path& root) {
  std::string h = "<article class=\"run\"><h3>" + image::escapeHtml(folder) + " <small>" +
                  image::escapeHtml(r.started) + ", " + image::escapeHtml(r.solver) +
                  "</small></h3>\n";
  const fs::path video = root / folder / (r.scene + ".mp4");
  if (fs::exists(video)) {
    h += "<video controls loop muted autoplay playsinline preload=\"auto\" src=\"" +
         image::escapeHtml(folder + "/" + r.scene + ".mp4") + "\"></video>\n";
  }
  h += "<div class=\"stills\">";
  for (const auto& [frame, t] : r.stills) {
    char name[64], caption[64];
    std::snprintf(name, sizeof name, "%s_%05d.png", r.scene.c_str(), frame);
    std::snprintf(caption, sizeof caption, "t = %.2f s", t);
    if (!fs::exists(root / folder / name)) continue;
    h += "<figure><img src=\"" + image::escapeHtml(folder + "/" + name) + "\" alt=\"" + name +
         "\"><figcaption>" + caption + "</figcaption></figure>";
  }
  h += "</div>\n<table class=\"params\"><tr><th>parameter</th><th>value</th></tr>";
  for (const auto& [k, v] : r.parameters)
    h += "<tr><td>" + image::escapeHtml(k) + "</td><td>" + image::escapeHtml(v) + "</td></tr>";
  h += "</table>\n<pre class=\"command\">" + image::escapeHtml(r.command()) +
       "</pre>\n<p class=\"files\">";
  size_t exported = 0;
  for (const auto& o : r.outputs) {
    const auto ext = fs::path(o.name).extension();
    const std::string stem = fs::path(o.name).stem().string();
    const bool perFrame = stem.size() > 5 && std::all_of(stem.end() - 5, stem.end(), ::isdigit);
    if ((ext == ".csv" || ext == ".ply") && perFrame)
      ++exported;  // --export, one a frame
    else if (ext != ".png" && ext != ".mp4")
      h += "<a href=\"" + image::escapeHtml(folder + "/" + o.name) + "\">" +
           image::escapeHtml(o.name) + "</a> ";
  }
  if (exported) h += std::to_string(exported) + " exported frame files; ";
  h += "<a href=\"" + image::escapeHtml(folder + "/run.json") + "\">run.json</a></p></article>\n";
  return h;
}

}  // namespace

void writeGallery(const fs::path& root) {
  copyKatex(root);
  const Catalogue catalogue(root);
  const auto rows = catalogue.query(
      "SELECT scene, folder, record FROM runs WHERE replaced = 0 ORDER BY scene, id DESC");
  std::map<std::string, std::vector<std::pair<std::string, RunRecord>>> byScene;
  for (const auto& row : rows.rows) {
    if (!fs::exists(root / row[1] / "run.json")) continue;  // removed by hand since
    byScene[row[0]].emplace_back(row[1], RunRecord::fromJson(row[2]));
  }
  std::string html =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>OpenSIM runs</title>\n"
      "<link rel=\"stylesheet\" href=\"katex/katex.min.css\">\n"
      "<script src=\"katex/katex.min.js\"></script>\n"
      "<style>body{font-family:sans-serif;background:#111;color:#ddd;margin:2em;max-width:80em}"
      "section{margin-bottom:3em}article{border-top:1px solid #333;padding:1em 0}"
      "video{max-width:48%;border:1px solid #333}figure{display:inline-block;margin:2px}"
      "figure img{max-width:20em;border:1px solid #333}figcaption{font-size:80%;color:#aaa}"
      "table{border-collapse:collapse}td,th{border:1px solid #333;padding:2px 8px}"
      "pre{background:#1b1b1b;padding:.5em;overflow-x:auto}a{color:#8cf}"
      ".notes{background:#181818;padding:1em}</style></head><body>\n"
      "<h1>OpenSIM runs</h1>\n<nav>";
  for (const auto& [scene, runs] : byScene)
    html += "<a href=\"#" + image::escapeHtml(scene) + "\">" + image::escapeHtml(scene) + "</a> (" +
            std::to_string(runs.size()) + ") ";
  html += "</nav>\n";
  for (const auto& [scene, runs] : byScene) {
    const RunRecord& first = runs.front().second;
    html += "<section id=\"" + image::escapeHtml(scene) + "\"><h2>" +
            image::escapeHtml(first.title) + " <small>(thesis " + image::escapeHtml(first.section) +
            ")</small></h2>\n";
    for (const auto& [folder, record] : runs) html += runHtml(record, folder, root);
    const std::string notes = notesFor(scene);
    if (!notes.empty())
      html += "<details open><summary>Teaching notes</summary><div class=\"notes\">" + notes +
              "</div></details>\n";
    html += "</section>\n";
  }
  html +=
      "<script>document.querySelectorAll('.math').forEach(function(e){katex.render("
      "e.textContent,e,{displayMode:e.classList.contains('display'),throwOnError:false,"
      "strict:false});});</script>\n</body></html>\n";
  base::writeFileAtomic(root / "index.html", html);
}

}  // namespace opensim::demos
