// studies/tune.h's run_tune as a library call: its own input rules, checked before any
// simulation or certificate (the full runs are in tests/apps/tune_cli_test.cc).
#include "studies/tune.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "configs/config.h"
#include "configs/tune_section.h"
#include "tests/shipped_configs.h"

namespace quadcert::studies {
namespace {

config::Config s2() { return quadcert::testing::shipped_config("paper_s2"); }

TEST(RunTune, AnEmptyFreeListIsRefused) {
  const config::Config cfg = s2();
  analysis::TuneParams p = config::read_tune(cfg, "fdoacm");
  p.free.clear();
  try {
    (void)run_tune(cfg, p);
    FAIL() << "an empty free list was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tune.free"), std::string::npos) << e.what();
  }
}

TEST(RunTune, InvalidParamsAreRefusedWithEveryProblem) {
  const config::Config cfg = s2();
  analysis::TuneParams p = config::read_tune(cfg, "fdoacm");
  p.starts = 0;
  p.max_ise_ratio = 0.5;
  try {
    (void)run_tune(cfg, p);
    FAIL() << "invalid params were accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("tune.starts"), std::string::npos) << m;
    EXPECT_NE(m.find("tune.max_ise_ratio"), std::string::npos) << m;
  }
}

TEST(RunTune, AFreePathTheFileLacksIsRefused) {
  const config::Config cfg = s2();
  analysis::TuneParams p = config::read_tune(cfg, "fdoacm");
  p.free = {{"controller.C9", 1, 2, 1.5}};
  EXPECT_THROW((void)run_tune(cfg, p), InputError);
}

}  // namespace
}  // namespace quadcert::studies
