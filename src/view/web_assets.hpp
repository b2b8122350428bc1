#pragma once
// The viewer's web assets, compiled into predgait_view at build time
// (CMakeLists.txt: npm ci, then esbuild bundles src/view/web/viewer.js with
// three.js into one minified script): the page template and that script.
#include <string_view>

namespace predgait::view {

/// src/view/web/page.html: markers @PREDGAIT_TITLE@, @PREDGAIT_DATA@ and
/// @PREDGAIT_SCRIPT@, in that order.
std::string_view viewerPageTemplate();
/// The bundled, minified viewer script (three.js inside).
std::string_view viewerScript();

}  // namespace predgait::view
