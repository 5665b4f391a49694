// The bad-config corpus (tests/data/bad_configs/): every NAME.yaml must be refused with an
// InputError whose message contains every line of NAME.expected; through the command line it
// must exit with code 2, print the message, and write nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "configs/config.h"
#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using testing::read_file;

fs::path corpus_dir() { return fs::path(QUADCERT_SOURCE_DIR) / "tests/data/bad_configs"; }

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(corpus_dir()))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> expected_lines(const std::string& name) {
  std::vector<std::string> out;
  std::istringstream in(read_file(corpus_dir() / (name + ".expected")));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

// The full text of every problem, one per line (what `quadcert` prints, less the header).
std::string message_of(const InputError& e) {
  std::string s = std::to_string(e.problems().size()) + " problems in the input\n";
  for (const Problem& p : e.problems()) s += p.str() + "\n";
  return s;
}

TEST(BadConfigs, CorpusHasAtLeast40CasesEachWithExpectations) {
  const auto names = corpus();
  EXPECT_GE(names.size(), 40u);
  for (const auto& n : names) {
    EXPECT_TRUE(fs::exists(corpus_dir() / (n + ".expected"))) << n << ".expected is missing";
    EXPECT_FALSE(expected_lines(n).empty()) << n << ".expected lists nothing";
  }
}

class BadConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(BadConfig, LoaderRefusesWithExpectedMessage) {
  const std::string name = GetParam();
  try {
    config::load_config((corpus_dir() / (name + ".yaml")).string());
    FAIL() << name << ".yaml was accepted";
  } catch (const InputError& e) {
    const std::string msg = message_of(e);
    for (const auto& want : expected_lines(name)) EXPECT_NE(msg.find(want), std::string::npos) << "want: " << want << "\ngot:\n" << msg;
    for (const Problem& p : e.problems()) {
      EXPECT_FALSE(p.field.empty()) << p.str();
      EXPECT_FALSE(p.rule.empty()) << p.str();
    }
  }
}

TEST_P(BadConfig, CommandExits2AndWritesNothing) {
  const std::string name = GetParam();
  const fs::path dir = testing::scratch_dir("bad_" + name);
  const fs::path out = dir / "out";
  const auto r = testing::run_quadcert({"simulate", (corpus_dir() / (name + ".yaml")).string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  for (const auto& want : expected_lines(name)) EXPECT_NE(r.err.find(want), std::string::npos) << "want: " << want << "\ngot:\n" << r.err;
  EXPECT_FALSE(fs::exists(out)) << "an output directory was created for a bad config";
  EXPECT_TRUE(r.out.empty()) << r.out;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadConfig, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace quadcert
