#include "studies/paper/data_dirs.h"

#include <string>
#include <system_error>

#include "common/errors.h"

namespace quadcert::studies {
namespace fs = std::filesystem;

std::vector<fs::path> paper_config_candidates() {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty()) out.push_back((exe.parent_path() / ".." / "share" / "quadcert" / "configs").lexically_normal());
#ifdef QUADCERT_SOURCE_CONFIGS
  out.emplace_back(QUADCERT_SOURCE_CONFIGS);
#endif
  out.emplace_back("configs");
  return out;
}

fs::path paper_configs_dir() {
  std::string searched;
  for (const fs::path& d : paper_config_candidates()) {
    std::error_code ec;
    bool all = true;
    for (const char* f : {"paper_s1.yaml", "paper_s2.yaml", "paper_fig3.yaml"}) all = all && fs::is_regular_file(d / f, ec);
    if (all) return d;
    searched += (searched.empty() ? "" : ", ") + d.string();
  }
  throw InputError("--configs", "", "the paper's configs (paper_s1.yaml, paper_s2.yaml, paper_fig3.yaml) are in none of: " +
                                        searched + "; give the directory with --configs");
}

}  // namespace quadcert::studies
