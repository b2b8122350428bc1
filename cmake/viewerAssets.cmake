# The viewer page's script (src/view/web/): npm ci installs the versions
# pinned by package-lock.json (three.js, esbuild) into the build tree,
# esbuild bundles viewer.js with three.js into one minified script, and
# embed.mjs compiles it and the page template into predgait_view, so the
# predgait binary writes view.html with no network or npm at run time.
if(NOT TARGET predgait_view)
  return()
endif()
find_program(PREDGAIT_NODE node)
find_program(PREDGAIT_NPM npm)
if(NOT PREDGAIT_NODE OR NOT PREDGAIT_NPM)
  message(FATAL_ERROR "the viewer (src/view) needs node and npm to build its page: run scripts/install-deps")
endif()
set(web_source ${PROJECT_SOURCE_DIR}/src/view/web)
set(web_build ${PROJECT_BINARY_DIR}/viewer-web)
add_custom_command(OUTPUT ${web_build}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${web_build}
  COMMAND ${CMAKE_COMMAND} -E copy ${web_source}/package.json ${web_source}/package-lock.json ${web_build}/
  COMMAND ${PREDGAIT_NPM} ci --prefix ${web_build} --no-audit --no-fund --loglevel=error
  DEPENDS ${web_source}/package.json ${web_source}/package-lock.json
  COMMENT "npm ci: the viewer's three.js and esbuild (versions from package-lock.json)")
add_custom_command(OUTPUT ${web_build}/viewer.min.js
  COMMAND ${CMAKE_COMMAND} -E copy ${web_source}/viewer.js ${web_build}/viewer.js
  COMMAND ${web_build}/node_modules/.bin/esbuild ${web_build}/viewer.js --bundle --minify --format=iife
    --target=es2020 --legal-comments=eof --log-level=warning --outfile=${web_build}/viewer.min.js
  DEPENDS ${web_source}/viewer.js ${web_build}/node_modules/.package-lock.json
  COMMENT "esbuild: bundling the viewer script with three.js")
add_custom_command(OUTPUT ${web_build}/web_assets.cpp
  COMMAND ${PREDGAIT_NODE} ${web_source}/embed.mjs ${web_source}/page.html ${web_build}/viewer.min.js
    ${web_build}/web_assets.cpp
  DEPENDS ${web_source}/embed.mjs ${web_source}/page.html ${web_build}/viewer.min.js
  COMMENT "embedding the viewer page into predgait_view")
target_sources(predgait_view PRIVATE ${web_build}/web_assets.cpp)
target_include_directories(predgait_view PRIVATE ${PROJECT_SOURCE_DIR}/src/view)
