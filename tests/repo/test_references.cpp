// Every reference in src/, tests/, bench/, docs/ and the shipped data and scripts can be followed
// by someone who has only the repository: none points to a specification kept outside it or to an
// issue tracker's numbers, and every "docs/model.md §N.M" names a section that docs/model.md has.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = IWDSIM_SOURCE_DIR;

/// Text files of the folders whose references must resolve, sorted for a stable report.
std::vector<fs::path> text_files() {
  static const std::set<std::string> kExtensions = {".cpp", ".hpp", ".cxx", ".h",   ".md",
                                                    ".js",  ".cjs", ".css", ".txt", ".yaml"};
  std::vector<fs::path> files;
  for (const char* folder :
       {"src", "tests", "bench", "docs", "vehicles", "roads", "scenarios", "scripts"})
    for (const auto& e : fs::recursive_directory_iterator(kRoot / folder))
      if (e.is_regular_file() && kExtensions.count(e.path().extension().string()))
        files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

struct Hit {
  std::string where;  ///< path relative to the source tree, ':', line
  std::string text;   ///< the line
};

/// Lines of every text file on which `pattern` is found.
std::vector<Hit> find(const std::regex& pattern) {
  std::vector<Hit> hits;
  for (const auto& file : text_files()) {
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (std::regex_search(line, pattern))
        hits.push_back({fs::relative(file, kRoot).string() + ":" + std::to_string(n), line});
  }
  return hits;
}

std::string report(const std::vector<Hit>& hits) {
  std::string s;
  for (const auto& h : hits) s += h.where + ": " + h.text + "\n";
  return s;
}

}  // namespace

TEST(References, NoneToAnOutsideSpecificationOrAnIssueNumber) {
  // The patterns are put together from pieces, so that this file does not match them itself.
  const std::string spec = std::string("SP") + "EC";
  const std::regex pattern(spec + " §|" + spec + " section|" + "[Ii][Ss][Ss][Uu][Ee][ sS]*#?[0-9]" +
                           "|\\(" + "#[0-9]+\\)");
  const auto hits = find(pattern);
  EXPECT_TRUE(hits.empty()) << hits.size()
                            << " references that cannot be followed from the repository; replace "
                               "them by the section of docs/model.md or docs/interface.md they "
                               "mean, or remove them:\n"
                            << report(hits);
}

TEST(References, ModelSectionsExist) {
  // Section numbers that docs/model.md has: "## 2. Wheels ..." gives 2, "### 2.3 Motor ..." 2.3.
  std::set<std::string> sections;
  {
    std::ifstream in(kRoot / "docs" / "model.md");
    const std::regex heading("^#{2,3} ([0-9]+(\\.[0-9]+)?)\\.? ");
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, heading)) sections.insert(m[1]);
  }
  for (const char* s : {"1",   "1.1", "1.2", "2",   "2.1", "2.2", "2.3", "3",   "3.1", "3.2", "3.3",
                        "3.4", "4",   "4.1", "4.2", "5",   "6",   "6.1", "6.2", "6.3", "7",   "9"})
    EXPECT_TRUE(sections.count(s)) << "docs/model.md has no section " << s;
  // Every "docs/model.md §N.M" elsewhere names one of them.
  std::vector<Hit> dangling;
  const std::regex ref("docs/model\\.md §([0-9]+(\\.[0-9]+)?)");
  for (const auto& h : find(ref))
    for (std::sregex_iterator it(h.text.begin(), h.text.end(), ref), end; it != end; ++it)
      if (!sections.count((*it)[1])) dangling.push_back({h.where, (*it)[0]});
  EXPECT_TRUE(dangling.empty()) << "references to sections docs/model.md does not have:\n"
                                << report(dangling);
  EXPECT_TRUE(fs::exists(kRoot / "docs" / "interface.md"));
}
