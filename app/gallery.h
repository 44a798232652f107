// The gallery page: <root>/index.html lists every run in the catalogue of <root> (not only
// the last render), grouped by scene: the video playing in the page, the stills with their
// times, the parameters, the command that re-runs it, the exported data, and the scene's
// teaching notes (docs/demos/<scene>.md, Markdown through cmark-gfm, equations typeset by
// KaTeX, which is copied beside the page so it works offline). Links are relative to the root.
#pragma once

#include <filesystem>
#include <string>

namespace opensim::demos {

// Writes <root>/index.html (atomically) and <root>/katex/. Throws naming what failed.
void writeGallery(const std::filesystem::path& root);

// Markdown to HTML; $...$ and $$...$$, and indented blocks that are equations (a line with
// '=' that is not a command), become <span class="math"> / <div class="math display"> with
// the TeX inside, for KaTeX to typeset in the page.
std::string notesToHtml(const std::string& markdown);

}  // namespace opensim::demos
