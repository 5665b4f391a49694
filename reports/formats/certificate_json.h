// Writers of the certificate: certificate.json (read back by the HTML report) and JUnit XML
// (one test case per check; a failing check is a <failure>, an unrequired failing check is
// reported as a failure too but its class name ends in ".advisory").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "configs/config.h"
#include "proofs_numeric/bound_series.h"
#include "proofs_numeric/certificate.h"

namespace quadcert::reports {

/// {"config", "config_sha256", "version", "certified", "policy", "checks": [...]}; NaN/inf → null.
/// Each check: id, channel, form, value, margin, holds, required, ref, note, latex, vacuous, evidence,
/// ratio_to_simulation (null: not a bound / no simulated time), hint (null, or for a failing
/// required check {"text", "margin_unit", "terms": [{"parameter", "unit", "value", "step",
/// "derivative", "derivative_2h"}]}: proofs_numeric/certify_hints.h).
nlohmann::json certificate_json(const std::string& config, const std::string& config_sha256,
                                const std::vector<proofs::Check>& checks, const proofs::Policy& policy);
/// The "checks" array alone (the rows as above), for files that hold certificate rows beside other
/// results (tune.json's certificate_before/after); checks_from_json reads {"checks": it} back.
nlohmann::json checks_json(const std::vector<proofs::Check>& checks);
/// Parses the "checks" array back (for tests and for reports reading a saved certificate).
/// Throws InputError when a field is missing or has the wrong type.
std::vector<proofs::Check> checks_from_json(const nlohmann::json& j);
/// The same with the provenance of `cfg` (reports/formats/resolved_parameters.h: the resolved parameters
/// — the certified gains among them —, defaults applied, warnings, version, git revision),
/// "runs": which runs the theorems were certified on and whether certify added one
/// (CertifyResult::runs_note; omitted when empty), and "series" (series_json; always written,
/// empty when there are none).
nlohmann::json certificate_json(const config::Config& cfg, const std::vector<proofs::Check>& checks,
                                const proofs::Policy& policy, const std::string& runs_note = "",
                                const std::vector<proofs::BoundSeries>& series = {});

/// The "series" array (proofs_numeric/bound_series.h): each {"check_id", "channel", "title",
/// "y_label", "premise", "evidence", "bound": {"t": [...], "v": [...]}, "simulated": {"t", "v"}}
/// — bound: V(t) <= v[k] for every t >= t[k] under the premise; simulated: one trajectory.
nlohmann::json series_json(const std::vector<proofs::BoundSeries>& series);
/// Reads the "series" array of a certificate back (empty when the certificate has none: older
/// certificates). Throws InputError when it is not an array, a field is missing or has the wrong
/// type, a number is not finite, or t and v differ in length.
std::vector<proofs::BoundSeries> series_from_json(const nlohmann::json& certificate);

/// JUnit XML: <testsuites><testsuite name=suite tests= failures=>
///   <testcase classname="quadcert.certify.<form>" name="<id>[<channel>]"> [<failure message=.../>]
/// Only required checks that fail (or are vacuous, type="Vacuous") count as failures; advisory
/// (unrequired) failing checks are written as <skipped message=…/> so CI shows them without
/// failing the build.
std::string junit_xml(const std::string& suite, const std::vector<proofs::Check>& checks);

/// Lines of the table are at most this wide: a row whose note does not fit has the note on the
/// following lines, indented and wrapped at word boundaries.
inline constexpr std::size_t kTableWidth = 120;
/// The fixed-width table printed by `quadcert certify`.
std::string certificate_table(const std::vector<proofs::Check>& checks);
/// The table headed by the gains it certifies (controller, observer, torque limit).
std::string certificate_table(const config::Config& cfg, const std::vector<proofs::Check>& checks);
/// `text` wrapped at spaces into lines of at most `width` characters after `indent` spaces (a
/// word longer than the line stays whole).
std::string wrap_text(const std::string& text, std::size_t indent, std::size_t width);

}  // namespace quadcert::reports
