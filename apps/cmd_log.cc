// `quadcert log FILE.ulg [--config AIRFRAME_OR_GAINS.yaml] [--out DIR] [--from T0 --to T1] [--emit FILE]`
// (docs/log.md): a PX4 flight log read (log.json: info, topics, parameters, messages, dropouts),
// with --config the flight identified (flight_signals.csv, class.yaml, the class in log.json),
// with a parameter file that has gains the envelope check against its assumptions (exit 1 when
// the flight left it), and with --emit a parameter file that replays the flight. The outputs are
// made by studies/log.h; this file only maps flags.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "studies/log.h"
#include "reports/formats/output_dir.h"

namespace quadcert::apps {

void add_log(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string ulog, config, out = "out/log", emit;
    double from = std::numeric_limits<double>::quiet_NaN(), to = std::numeric_limits<double>::quiet_NaN();
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("log", "Read a PX4 flight log (ULog), identify the disturbance class flown, check it against a certificate");
  sub->add_option("FILE", o->ulog, "PX4 ULog file (.ulg)")->required();
  sub->add_option("--config", o->config,
                  "parameter file (gains: identification, envelope check, --emit) or airframe file (plant.J, log:, motors:)");
  sub->add_option("--from", o->from, "start of the window, s since the log's start (default: the first take-off)");
  sub->add_option("--to", o->to, "end of the window, s since the log's start (default: the last landing)");
  sub->add_option("--emit", o->emit, "write a parameter file that replays the flight (reference and disturbance of kind log)");
  sub->add_option("--out", o->out, "output directory (log.json, flight_signals.csv, class.yaml)")->capture_default_str();
  sub->callback([o, &result] {
    for (const auto& [flag, v] : {std::pair{"--from", o->from}, std::pair{"--to", o->to}})
      if (!std::isnan(v) && !(std::isfinite(v) && v >= 0)) throw InputError(flag, format_value(v), "must be finite, >= 0 (s since the log's start)");
    if (!o->emit.empty()) reports::check_writable_file(o->emit, "--emit");
    studies::LogOptions lo{o->ulog, o->config, {o->from, o->to}, o->emit};
    const studies::LogResult res = studies::run_log(lo);
    reports::OutputDir out(o->out, result.run);
    out.write("log.json", res.log_json.dump(2) + "\n");
    if (!res.signals_csv.empty()) out.write("flight_signals.csv", res.signals_csv);
    if (!res.class_yaml.empty()) out.write("class.yaml", res.class_yaml);
    out.commit();
    if (!res.emitted.empty()) reports::write_file_atomically(o->emit, res.emitted, "--emit");
    std::cerr << fmt::format("log: {}: {} topics, {} messages, {} parameters, {} dropouts, {} warnings\n", o->ulog, res.log.topics.size(),
                             res.log.messages.size() + res.log.events.size(), res.log.parameters.size(), res.log.dropouts.size(),
                             res.log.warnings.size());
    if (res.id) {
      const auto& c = res.id->cls;
      std::cerr << fmt::format("log: window [{:.3f}, {:.3f}] s; class: D = [{:.4g}, {:.4g}, {:.4g}] rad/s², rate = [{:.4g}, {:.4g}, {:.4g}] rad/s³, {} steps\n",
                               res.id->window.from, res.id->window.to, c.D[0], c.D[1], c.D[2], c.rate[0], c.rate[1], c.rate[2], c.steps.size());
    }
    for (const std::string& n : res.notes) std::cerr << "log: " << n << "\n";
    if (!res.emitted.empty()) std::cerr << fmt::format("log: wrote {} (the flight replayed)\n", o->emit);
    std::cerr << fmt::format("log: wrote {}/log.json{}\n", o->out, res.id ? ", flight_signals.csv, class.yaml" : "");
    result.code = kExitOk;
    if (res.envelope) {
      std::cout << "envelope: " << res.envelope->summary << "\n";
      if (!res.envelope->inside) result.code = kExitConditionFailed;
    }
  });
}

}  // namespace quadcert::apps
