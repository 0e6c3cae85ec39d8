// The simulated-user library neither includes nor links the learner (feature code), and needs no roscpp.
#include <elf.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) {
    if (!item.empty()) parts.push_back(item);
  }
  return parts;
}

std::map<std::string, std::string> readManifest() {
  std::map<std::string, std::string> m;
  std::istringstream in(readFile(COACTIVE_SIM_MANIFEST));
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) m[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return m;
}

/// Lines of `text` that include a learner header ("coactive_learner/..." in quotes or angle brackets).
std::vector<std::string> learnerIncludes(const std::string& text) {
  static const std::regex include(R"(^\s*#\s*include\s*[<"]\s*coactive_learner/)");
  std::vector<std::string> hits;
  for (const std::string& line : split(text, '\n')) {
    if (std::regex_search(line, include)) hits.push_back(line);
  }
  return hits;
}

/// Package headers a source includes in quotes, e.g. "coactive_sim/expert.h".
std::vector<std::string> packageIncludes(const std::string& text) {
  static const std::regex include(R"(^\s*#\s*include\s*"(coactive_sim/[^"]+)\")");
  std::vector<std::string> found;
  for (const std::string& line : split(text, '\n')) {
    std::smatch m;
    if (std::regex_search(line, m, include)) found.push_back(m[1]);
  }
  return found;
}

/// Items of a link or include list that name the learner.
std::vector<std::string> learnerItems(const std::vector<std::string>& items) {
  std::vector<std::string> hits;
  for (const std::string& item : items) {
    if (item.find("coactive_learner") != std::string::npos) hits.push_back(item);
  }
  return hits;
}

/// DT_NEEDED entries of an ELF64 shared object; empty with `error` set when the file is not one.
std::vector<std::string> neededLibraries(const std::string& path, std::string* error) {
  const std::string data = readFile(path);
  if (data.size() < sizeof(Elf64_Ehdr) || std::memcmp(data.data(), ELFMAG, SELFMAG) != 0 ||
      data[EI_CLASS] != ELFCLASS64) {
    *error = path + " is not a 64-bit ELF file";
    return {};
  }
  Elf64_Ehdr header;
  std::memcpy(&header, data.data(), sizeof(header));
  auto section = [&](std::size_t i) {
    Elf64_Shdr s;
    std::memcpy(&s, data.data() + header.e_shoff + i * header.e_shentsize, sizeof(s));
    return s;
  };
  if (header.e_shoff + static_cast<std::size_t>(header.e_shnum) * header.e_shentsize > data.size()) {
    *error = path + ": truncated section table";
    return {};
  }
  std::vector<std::string> needed;
  for (std::size_t i = 0; i < header.e_shnum; ++i) {
    const Elf64_Shdr dynamic = section(i);
    if (dynamic.sh_type != SHT_DYNAMIC) continue;
    const Elf64_Shdr strings = section(dynamic.sh_link);
    for (std::size_t off = 0; off + sizeof(Elf64_Dyn) <= dynamic.sh_size; off += sizeof(Elf64_Dyn)) {
      Elf64_Dyn entry;
      std::memcpy(&entry, data.data() + dynamic.sh_offset + off, sizeof(entry));
      if (entry.d_tag == DT_NULL) break;
      if (entry.d_tag == DT_NEEDED && strings.sh_offset + entry.d_un.d_val < data.size()) {
        needed.emplace_back(data.c_str() + strings.sh_offset + entry.d_un.d_val);
      }
    }
  }
  if (needed.empty()) *error = path + ": no dynamic section with DT_NEEDED entries";
  return needed;
}

/// Libraries `path` needs, following the project's own libraries (libcoactive_*) found beside it.
std::set<std::string> neededClosure(const std::string& path, std::string* error) {
  const std::string dir = path.substr(0, path.find_last_of('/') + 1);
  std::set<std::string> seen;
  std::vector<std::string> todo = {path};
  while (!todo.empty()) {
    const std::string next = todo.back();
    todo.pop_back();
    for (const std::string& lib : neededLibraries(next, error)) {
      if (!seen.insert(lib).second) continue;
      if (lib.rfind("libcoactive_", 0) == 0 && std::ifstream(dir + lib).good()) todo.push_back(dir + lib);
    }
  }
  return seen;
}

TEST(Independence, DetectorsCatchViolations) {
  EXPECT_EQ(learnerIncludes("#include \"coactive_learner/features.h\"\nint x;\n").size(), 1u);
  EXPECT_EQ(learnerIncludes("  #  include <coactive_learner/tpp.h>\n").size(), 1u);
  EXPECT_TRUE(learnerIncludes("// not coactive_learner/features.h\n#include \"coactive_sim/expert.h\"\n").empty());
  EXPECT_EQ(learnerItems({"coactive_planner_core", "/x/devel/lib/libcoactive_learner_core.so"}).size(), 1u);
  EXPECT_EQ(packageIncludes("#include \"coactive_sim/expert_geometry.h\"\n").at(0), "coactive_sim/expert_geometry.h");
}

TEST(Independence, UsersLibrarySourcesIncludeNoLearnerHeader) {
  const auto manifest = readManifest();
  const std::string dir = manifest.at("source_dir") + "/";
  const std::vector<std::string> sources = split(manifest.at("sources"), ';');
  ASSERT_GE(sources.size(), 3u);
  std::set<std::string> scanned;
  std::vector<std::string> todo;
  for (const std::string& s : sources) todo.push_back(s[0] == '/' ? s : dir + s);
  while (!todo.empty()) {
    const std::string file = todo.back();
    todo.pop_back();
    if (!scanned.insert(file).second) continue;
    const std::string text = readFile(file);
    ASSERT_FALSE(text.empty()) << "cannot read " << file;
    for (const std::string& hit : learnerIncludes(text)) ADD_FAILURE() << file << ": " << hit;
    for (const std::string& header : packageIncludes(text)) todo.push_back(dir + "include/" + header);
  }
  EXPECT_GT(scanned.size(), sources.size());  // the package headers were followed too
}

TEST(Independence, UsersLibraryLinksNoLearnerLibrary) {
  const auto manifest = readManifest();
  const std::vector<std::string> link = split(manifest.at("link"), ';');
  EXPECT_FALSE(link.empty());
  for (const std::string& hit : learnerItems(link)) ADD_FAILURE() << "links " << hit;
  for (const std::string& hit : learnerItems(split(manifest.at("include_dirs"), ';'))) {
    ADD_FAILURE() << "include path " << hit;
  }

  std::string error;
  const std::set<std::string> needed = neededClosure(manifest.at("library"), &error);
  ASSERT_FALSE(needed.empty()) << error;
  EXPECT_TRUE(needed.count("libcoactive_core.so")) << "the DT_NEEDED reader found no project library";
  for (const std::string& lib : needed) {
    EXPECT_EQ(lib.find("coactive_learner"), std::string::npos) << "needs " << lib;
    EXPECT_EQ(lib.find("libroscpp"), std::string::npos) << "needs " << lib << " (the users library is ROS-free)";
  }
}

}  // namespace
