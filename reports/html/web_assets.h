// The report's front-end (uPlot + KaTeX + reports/web/src), bundled by reports/web/build.mjs at
// build time and embedded in the binary. When the build could not bundle it (reports/web/
// node_modules missing: run `npm ci` in reports/web and re-run cmake), available() is false
// and the HTML writer refuses to produce a report without its scripts.
#pragma once

#include <string_view>

namespace quadcert::reports::web {

bool available();
std::string_view script();       ///< one JS text: uPlot, KaTeX, report.js
std::string_view stylesheet();   ///< one CSS text, KaTeX's woff2 fonts inlined as data: URIs
std::string_view uplot_version();
std::string_view katex_version();
std::string_view bundle_sha256();

}  // namespace quadcert::reports::web
