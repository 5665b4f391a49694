// `quadcert certify CONFIG [--out DIR] [--junit FILE] [--require LIST] [--samples N]`
// Rows M.<margin> (analysis/margin_checks.h) come from margins.thresholds; --require may name them.
// Exit: 0 every required check holds; 1 one fails (named on stderr); 2 bad input; 3 numerical failure.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "proofs_numeric/certify.h"
#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "studies/certify.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "reports/formats/certificate_json.h"
#include "reports/formats/output_dir.h"

namespace quadcert::apps {

void add_certify(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, out = "out/certify", junit, require;
    int samples = 0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "certify", "Check Theorems 1-2 of the paper on the configured gains (printed, optimised and sound forms)");
  sub->add_option("CONFIG", o->config, "YAML parameter file (e.g. configs/paper_s2.yaml)")->required();
  sub->add_option("--out", o->out, "output directory (certificate.json)")->capture_default_str();
  sub->add_option("--junit", o->junit, "also write JUnit XML to this file (one test case per check)");
  CLI::Option* require_opt = sub->add_option("--require", o->require,
                  "comma-separated checks that must hold: forms (printed, optimised, sound), all, none, ids "
                  "(T2.Pi), prefixes (T1s.*), id:channel (T2.Pi:q), '-' to exclude; replaces certify.require");
  sub->add_option("--samples", o->samples, "direct-check samples (default: certify.direct.samples, 20000)")
      ->check(flags::integer(1, 100000000));
  sub->callback([o, &result, require_opt] {
    config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    config::require_attitude_loop(cfg, "certify");
    proofs::CertifyOptions opts;
    if (require_opt->count() > 0) {
      // an empty list would require nothing and certify anything: an input error (certify() says so)
      opts.require = proofs::split_list(o->require);
    }
    if (o->samples < 0) throw InputError("--samples", std::to_string(o->samples), "must be >= 1");
    opts.samples = o->samples;
    // before the run: a JUnit path that cannot be written must not leave certificate.json alone
    if (!o->junit.empty()) reports::check_writable_file(o->junit, "--junit");
    std::cerr << fmt::format("certify: {} ({})\n", cfg.name, cfg.path);
    // the theorems plus the margin rows M.* of margins.thresholds (studies/certify.h)
    const proofs::CertifyResult r = studies::run_certify(cfg, opts).result;
    std::cerr << "certify: " << r.runs_note << "\n";
    std::cout << reports::certificate_table(cfg, r.checks);
    reports::OutputDir out(o->out, result.run);
    out.write("certificate.json", reports::certificate_json(cfg, r.checks, r.policy, r.runs_note, r.series).dump(2) + "\n");
    out.commit();
    if (!o->junit.empty()) reports::write_file_atomically(o->junit, reports::junit_xml("quadcert certify " + cfg.name, r.checks), "--junit");
    std::cerr << fmt::format("certify: wrote {}/certificate.json{}\n", o->out,
                             o->junit.empty() ? "" : " and " + o->junit);
    if (r.certified) {
      std::cerr << "certify: CERTIFIED — every required check holds; " << proofs::evidence_summary(r.checks).text << "\n";
      result.code = kExitOk;
    } else {
      std::cerr << "certify: NOT CERTIFIED — required checks fail: " << r.failed_summary << "\n";
      for (const auto& c : r.checks)
        if (!c.hint.text.empty()) std::cerr << reports::wrap_text("certify: HINT: " + c.hint.text, 0, reports::kTableWidth);
      result.code = kExitConditionFailed;
    }
  });
}

}  // namespace quadcert::apps
