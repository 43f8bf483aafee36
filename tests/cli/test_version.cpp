// `iwdsim --version` (docs/interface.md "Commands"): the version, the build id set at build
// time, the commit and the library versions, without a display; and the help texts in one
// voice.
#include <gtest/gtest.h>

#include <cctype>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "io/build_info.hpp"

using namespace iwdsim;

namespace {

/// The value after `label` on its line of `text` ("" when there is no such line).
std::string field(const std::string& text, const std::string& label) {
  const auto at = text.find("  " + label + " ");
  if (at == std::string::npos) return "";
  const auto from = text.find_first_not_of(' ', at + 2 + label.size());
  return text.substr(from, text.find('\n', from) - from);
}

}  // namespace

// Without DISPLAY or a Wayland socket, and with no usable video driver: it opens nothing.
TEST(Version, PrintsVersionBuildIdAndLibrariesWithoutADisplay) {
  const auto d = test::scratch("version");
  const auto r =
      test::iwdsim("--version", d, "unset DISPLAY WAYLAND_DISPLAY; SDL_VIDEODRIVER=no-such-driver");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind(std::string("iwdsim ") + io::version() + "\n", 0), 0u) << r.out;
  // The id is the build's, compiled in: the same in this test executable as in iwdsim, though
  // the two executables differ (a hash of /proc/self/exe would not be).
  const std::string id = field(r.out, "build id");
  EXPECT_TRUE(std::regex_match(id, std::regex("[0-9a-f]{64}"))) << r.out;
  EXPECT_EQ(id, io::build_id());
  EXPECT_EQ(field(r.out, "commit"), io::build_commit());
  EXPECT_TRUE(std::regex_match(field(r.out, "SUNDIALS"),
                               std::regex(R"(\d+\.\d+\.\d+ \(built with \d+\.\d+\.\d+\))")))
      << r.out;
#ifdef IWDSIM_WINDOW
  EXPECT_TRUE(std::regex_match(field(r.out, "SDL"),
                               std::regex(R"(\d+\.\d+\.\d+ \(built with \d+\.\d+\.\d+\))")))
      << r.out;
#else
  EXPECT_EQ(field(r.out, "SDL"), "not in this build (IWDSIM_WINDOW=OFF)") << r.out;
#endif
}

// Every command's and option's help: capitalised, without a closing full stop, commands in the
// imperative (their first word a verb of this list), a unit in brackets where the option names
// one (-m, -s).
TEST(Version, HelpTextsSpeakInOneVoice) {
  const auto d = test::scratch("help");
  const auto top = test::iwdsim("--help", d);
  ASSERT_EQ(top.status, 0) << top.err;
  const std::regex command_line(R"(^  ([a-z]+) +(\S.*)$)");
  const std::regex option_line(R"(^  ([-a-zA-Z][-a-zA-Z,]*)\b.*?\s{2,}(\S.*)$)");
  const std::regex name_only(R"(^  ([-a-zA-Z][-a-zA-Z,]*)\b(?: \S+)*$)");
  const std::regex text_only(R"(^ {8,}(\S.*)$)");
  const std::regex verbs("^(Run|Find|Validate|Rebuild|Generate|Drive|List|Combine|Not|Fit) .*");
  std::vector<std::string> commands;
  std::smatch m;
  std::istringstream lines(top.out);
  bool in_commands = false;
  for (std::string l; std::getline(lines, l);) {
    if (l == "Subcommands:") in_commands = true;
    if (in_commands && std::regex_match(l, m, command_line)) {
      commands.push_back(m[1]);
      EXPECT_TRUE(std::regex_match(std::string(m[2]), verbs)) << l;
    }
  }
  EXPECT_GE(commands.size(), 6u) << top.out;
  // A command that only groups others (`road`, usage "... SUBCOMMAND") has its own checked
  // instead.
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const std::string c = commands[i];
    const auto h = test::iwdsim(c + " --help", d);
    if (h.out.find("[OPTIONS] SUBCOMMAND\n") != std::string::npos) {
      std::istringstream subs(h.out);
      bool in_subs = false;
      for (std::string l; std::getline(subs, l);) {
        if (l == "Subcommands:") in_subs = true;
        if (in_subs && std::regex_match(l, m, command_line)) {
          commands.push_back(c + " " + std::string(m[1]));
          EXPECT_TRUE(std::regex_match(std::string(m[2]), verbs)) << l;
        }
      }
      continue;
    }
    std::istringstream in(h.out);
    std::string section, pending;
    std::size_t seen = 0;
    for (std::string l; std::getline(in, l);) {
      if (!l.empty() && l.back() == ':' && l.front() != ' ') section = l;
      if (section != "Options:" && section != "Positionals:") continue;
      // A long name puts its text on the next line, indented.
      std::string name, text;
      if (std::regex_match(l, m, option_line)) {
        name = m[1];
        text = m[2];
      } else if (std::regex_match(l, m, name_only)) {
        pending = m[1];
        continue;
      } else if (!pending.empty() && std::regex_match(l, m, text_only)) {
        name = pending;
        text = m[1];
      } else {
        continue;
      }
      pending.clear();
      ++seen;
      EXPECT_TRUE(std::isupper(static_cast<unsigned char>(text[0]))) << c << ": " << l;
      EXPECT_NE(text.back(), '.') << c << ": " << l;
      const auto ends_with = [&](const char* suffix) {
        return name.size() > 2 && name.compare(name.size() - 2, 2, suffix) == 0;
      };
      if (ends_with("-m") || ends_with("-s")) {
        EXPECT_NE(text.find('['), std::string::npos) << c << ": " << l;
      }
    }
    EXPECT_GE(seen, 2u) << c << ":\n" << h.out;
  }
}
