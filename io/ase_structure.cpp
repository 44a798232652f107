#include "io/ase_structure.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/vertex_order.h"

namespace opensim::io::detail {
namespace {

// Blocks whose place assimp's grammar fixes: a block of these is only read inside its parent.
const std::map<std::string, std::vector<std::string>> kParentOf = {
    {"*MESH", {"*GEOMOBJECT"}},
    {"*MESH_VERTEX_LIST", {"*MESH"}},
    {"*MESH_FACE_LIST", {"*MESH"}},
    {"*MESH_TVERTLIST", {"*MESH", "*MESH_MAPPINGCHANNEL"}},
    {"*MESH_TFACELIST", {"*MESH", "*MESH_MAPPINGCHANNEL"}},
    {"*MESH_CVERTLIST", {"*MESH"}},
    {"*MESH_CFACELIST", {"*MESH"}},
    {"*MESH_NORMALS", {"*MESH"}},
    {"*MESH_MAPPINGCHANNEL", {"*MESH"}},
    {"*MATERIAL", {"*MATERIAL_LIST"}},
    {"*SUBMATERIAL", {"*MATERIAL", "*SUBMATERIAL"}},
};

// A list entry: the block it must be in, the count that sizes it (declared in that block's
// parent), how many numbers follow the index, and which earlier count bounds its references
// (the three after "A:", "B:", "C:" for faces) or its index.
struct EntryRule {
  std::vector<std::string> blocks;
  std::string count;
  int numbers = 0;
  std::string refsBelow, indexAlsoBelow;
};
const std::map<std::string, EntryRule> kEntries = {
    {"*MESH_VERTEX", {{"*MESH_VERTEX_LIST"}, "*MESH_NUMVERTEX", 3, "", ""}},
    {"*MESH_FACE", {{"*MESH_FACE_LIST"}, "*MESH_NUMFACES", 0, "*MESH_NUMVERTEX", ""}},
    {"*MESH_TVERT", {{"*MESH_TVERTLIST"}, "*MESH_NUMTVERTEX", 2, "", ""}},
    {"*MESH_TFACE",
     {{"*MESH_TFACELIST"}, "*MESH_NUMTVFACES", 3, "*MESH_NUMTVERTEX", "*MESH_NUMFACES"}},
    {"*MESH_VERTCOL", {{"*MESH_CVERTLIST"}, "*MESH_NUMCVERTEX", 3, "", ""}},
    {"*MESH_CFACE",
     {{"*MESH_CFACELIST"}, "*MESH_NUMCVFACES", 3, "*MESH_NUMCVERTEX", "*MESH_NUMFACES"}},
    {"*MESH_FACENORMAL", {{"*MESH_NORMALS"}, "", 3, "", "*MESH_NUMFACES"}},
    {"*MESH_VERTEXNORMAL", {{"*MESH_NORMALS"}, "", 3, "", "*MESH_NUMVERTEX"}},
    {"*MATERIAL", {{"*MATERIAL_LIST"}, "*MATERIAL_COUNT", 0, "", ""}},
    {"*SUBMATERIAL", {{"*MATERIAL", "*SUBMATERIAL"}, "*NUMSUBMTLS", 0, "", ""}},
};

// The most entries all of a file's lists may declare together.
constexpr long kMaxDeclared = 4 * kMaxMeshVertices;

struct List {
  long declared = 0, line = 0;
  std::vector<bool> seen;
  long count = 0;
};

struct Block {
  std::string keyword;
  long line = 0;
  std::map<std::string, List> lists;  // counts declared directly in this block
};

bool parseIndex(const std::string& token, long& value) {
  if (token.empty() || token.size() > 12) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtol(token.c_str(), &end, 10);
  if (end == token.c_str()) return false;  // no digit (":" alone is not 0)
  if (*end == ':') ++end;                  // "*MESH_FACE 0:"
  return *end == '\0' && errno == 0 && value >= 0 && token[0] != '-' && token[0] != '+';
}

class Checker {
 public:
  explicit Checker(const std::filesystem::path& path) : path_(path) {}

  void line(const std::string& text) {
    ++number_;
    std::istringstream words(text);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (!tokens.empty() && tokens[0][0] == '*') keyword(tokens);
    if (!tokens.empty()) entryOnlyFirst(text, text.find(tokens[0]) + tokens[0].size());
    bool quoted = false;
    for (char c : text) {
      if (c == '"') quoted = !quoted;
      if (quoted) continue;
      if (c == '{') open(tokens.empty() ? "" : tokens[0]);
      if (c == '}') close();
    }
  }

  void finish() {
    if (blocks_.size() > 1)
      failAt(path_, number_,
             "the file ends inside " + blocks_.back().keyword + " (opened at line " +
                 std::to_string(blocks_.back().line) + "): a '}' is missing");
    closeLists(blocks_.front());
  }

 private:
  void open(const std::string& keyword) {
    if (blocks_.size() > 64) failAt(path_, number_, "blocks nest deeper than 64");
    if (const auto parent = kParentOf.find(keyword); parent != kParentOf.end()) {
      bool placed = false;
      for (const auto& p : parent->second) placed = placed || blocks_.back().keyword == p;
      if (!placed)
        failAt(path_, number_, keyword + " { outside " + parent->second.front() + " { }");
    }
    blocks_.push_back({keyword, number_, {}});
  }

  void close() {
    if (blocks_.size() == 1) failAt(path_, number_, "'}' without a block to close");
    closeLists(blocks_.back());
    checkCornerLists(blocks_.back());
    blocks_.pop_back();
  }

  void closeLists(const Block& block) {
    for (const auto& [count, list] : block.lists)
      if (list.count != list.declared)
        failAt(path_, list.line,
               count + " " + std::to_string(list.declared) + " but the list holds " +
                   std::to_string(list.count) + " entries (each index from 0 once)");
  }

  // assimp reads every face's texture (colour) corners once a mesh or mapping channel has
  // texture (colour) vertices: with any, each *MESH_FACE needs its entry (a missing or short
  // face list segfaulted inside libassimp, found by fuzz_mesh_ase).
  void checkCornerLists(const Block& block) {
    for (const auto& [vertices, faces] :
         {std::pair<std::string, std::string>{"*MESH_NUMTVERTEX", "*MESH_NUMTVFACES"},
          {"*MESH_NUMCVERTEX", "*MESH_NUMCVFACES"}}) {
      const auto v = block.lists.find(vertices);
      if (v == block.lists.end() || v->second.declared == 0) continue;
      const List* meshFaces = find("*MESH_NUMFACES", blocks_.size());
      const long need = meshFaces ? meshFaces->declared : 0;
      const auto f = block.lists.find(faces);
      if (f == block.lists.end() || f->second.declared != need)
        failAt(path_, v->second.line,
               vertices + " " + std::to_string(v->second.declared) + " needs " + faces + " " +
                   std::to_string(need) + " (one entry per *MESH_FACE), got " +
                   (f == block.lists.end() ? "none" : std::to_string(f->second.declared)));
    }
  }
  // assimp takes a '*' keyword wherever it is on a line: a list entry or a count after a
  // line's first word ("AB: 1 *MESH_FACE 1 CA: 0") is read as another entry (a SEGV inside
  // libassimp, found by fuzz_mesh_ase), so those must start their line.
  void entryOnlyFirst(const std::string& text, size_t from) {
    for (size_t star = text.find('*', from); star != std::string::npos;
         star = text.find('*', star + 1)) {
      size_t end = star + 1;
      while (end < text.size() &&
             (std::isupper(static_cast<unsigned char>(text[end])) ||
              std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '_'))
        ++end;
      const std::string word = text.substr(star, end - star);
      const bool entry = kEntries.count(word) != 0;
      const bool count = std::any_of(kEntries.begin(), kEntries.end(),
                                     [&](const auto& e) { return e.second.count == word; });
      if (entry || count) failAt(path_, number_, word + " must be the first word of its line");
    }
  }
  // The nearest enclosing block's list declared by `count` (nullptr: none).
  List* find(const std::string& count, size_t below) {
    for (size_t k = below; k-- > 0;)
      if (auto it = blocks_[k].lists.find(count); it != blocks_[k].lists.end()) return &it->second;
    return nullptr;
  }

  long bound(const std::string& count, const std::string& entry, size_t below) {
    const List* list = find(count, below);
    if (!list) failAt(path_, number_, entry + " before its block's " + count);
    return list->declared;
  }

  void keyword(const std::vector<std::string>& tokens) {
    const std::string& key = tokens[0];
    const bool isCount = std::any_of(kEntries.begin(), kEntries.end(),
                                     [&](const auto& e) { return e.second.count == key; });
    if (isCount) return declare(tokens);
    if (key == "*MATERIAL_REF") return materialRef(tokens);
    const auto rule = kEntries.find(key);
    if (rule == kEntries.end()) return;
    const EntryRule& r = rule->second;
    // Read before this line's '{' opens anything: "*MATERIAL 0 {" is in its *MATERIAL_LIST.
    if (std::find(r.blocks.begin(), r.blocks.end(), blocks_.back().keyword) == r.blocks.end())
      failAt(path_, number_, key + " outside " + r.blocks.front() + " { }");
    long index = -1;
    if (tokens.size() < 2 || !parseIndex(tokens[1], index))
      failAt(path_, number_,
             key + ": expected an index >= 0, got '" +
                 (tokens.size() < 2 ? std::string() : tokens[1]) + "'");
    const size_t scope = blocks_.size();
    if (!r.indexAlsoBelow.empty() && index >= bound(r.indexAlsoBelow, key, scope))
      failAt(path_, number_, key + " " + std::to_string(index) + " is past " + r.indexAlsoBelow);
    if (!r.count.empty()) {
      List* list = find(r.count, scope);
      if (!list) failAt(path_, number_, key + " before its block's " + r.count);
      if (index >= list->declared)
        failAt(path_, number_,
               key + " " + std::to_string(index) + " is past its " + r.count + " " +
                   std::to_string(list->declared));
      if (list->seen[size_t(index)])
        failAt(path_, number_, key + " " + std::to_string(index) + " is listed twice");
      list->seen[size_t(index)] = true;
      ++list->count;
    }
    std::vector<std::string> values(tokens.begin() + 2, tokens.end());
    if (key == "*MESH_FACE") values = faceCorners(tokens);
    if (int(values.size()) < std::max(r.numbers, r.refsBelow.empty() ? 0 : 3))
      failAt(path_, number_, key + ": expected " + std::to_string(r.numbers) + " numbers");
    for (size_t k = 0; k < size_t(r.numbers); ++k) {
      char* end = nullptr;
      const double v = std::strtod(values[k].c_str(), &end);
      if (*end != '\0' || !std::isfinite(v))
        failAt(path_, number_, key + ": '" + values[k] + "' is not a finite number");
    }
    if (r.refsBelow.empty()) return;
    const long limit = bound(r.refsBelow, key, scope);
    for (size_t k = 0; k < 3; ++k) {
      long ref = -1;
      if (!parseIndex(values[k], ref) || ref >= limit)
        failAt(path_, number_,
               key + " " + std::to_string(index) + ": '" + values[k] + "' is not an index below " +
                   r.refsBelow + " " + std::to_string(limit));
    }
  }

  // "*MESH_FACE 0: A: 3 B: 1 C: 0 AB: ..." -> the three corners.
  std::vector<std::string> faceCorners(const std::vector<std::string>& tokens) {
    std::vector<std::string> corners;
    for (const char* label : {"A:", "B:", "C:"}) {
      const size_t k = size_t(2 + 2 * corners.size());
      if (k + 1 >= tokens.size() || tokens[k] != label)
        failAt(path_, number_, "*MESH_FACE: expected 'INDEX: A: a B: b C: c'");
      corners.push_back(tokens[k + 1]);
    }
    return corners;
  }

  void declare(const std::vector<std::string>& tokens) {
    long n = -1;
    if (tokens.size() < 2 || !parseIndex(tokens[1], n) || tokens[1].back() == ':' ||
        n > kMaxMeshVertices || declared_ + n > kMaxDeclared)
      failAt(path_, number_,
             tokens[0] + " must be a count from 0 to " + std::to_string(kMaxMeshVertices));
    declared_ += n;
    auto& lists = blocks_.back().lists;
    if (lists.count(tokens[0])) failAt(path_, number_, tokens[0] + " declared twice in a block");
    if (tokens[0] == "*MATERIAL_COUNT") materials_ = n;
    List& list = lists[tokens[0]];
    list.declared = n;
    list.line = number_;
    list.seen.assign(size_t(n), false);
  }

  void materialRef(const std::vector<std::string>& tokens) {
    long ref = -1;
    if (tokens.size() < 2 || !parseIndex(tokens[1], ref) || ref >= std::max(materials_, 1L))
      failAt(path_, number_,
             "*MATERIAL_REF must name one of the *MATERIAL_COUNT " + std::to_string(materials_) +
                 " materials");
  }

  const std::filesystem::path& path_;
  std::vector<Block> blocks_{Block{"file", 0, {}}};
  long number_ = 0, declared_ = 0, materials_ = 0;
};

}  // namespace

void checkAseStructure(std::istream& in, const std::filesystem::path& path) {
  Checker checker(path);
  for (std::string line; std::getline(in, line);) checker.line(line);
  checker.finish();
}

}  // namespace opensim::io::detail
