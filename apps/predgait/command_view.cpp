// predgait view OUT_DIR [--html FILE] [--model MODEL]: writes the 3D viewer
// page of a results folder (docs/viewer.md), by default OUT_DIR/view.html.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "predgait/core/error.hpp"
#include "predgait/view/view_page.hpp"

namespace predgait::cli {

int runView(const Args& given) {
  Args args = given;
  const char* usage = "usage: predgait view OUT_DIR [--html FILE] [--model MODEL]\n";
  if (printedHelp(args, usage,
                  "  Writes a self-contained HTML page (no network, no server) animating the results folder's\n"
                  "  gait cycle in 3D; default FILE is OUT_DIR/view.html, default MODEL OUT_DIR/model.urdf\n"
                  "  (docs/viewer.md). What cannot be drawn is named in warnings, on stderr and on the page.\n"
                  "  FILE is replaced only if it is a view page (predgait view's or a solve's).\n"))
    return 0;
  view::ViewOptions options;
  const std::optional<std::string> html = takeOption(args, "--html");
  if (const auto model = takeOption(args, "--model")) options.modelFile = *model;
  requireArguments(args, {"OUT_DIR"}, usage);
  if (!std::filesystem::is_directory(args[0])) throw Error(args[0] + ": not a results folder (no such folder)");
  const std::string file = html ? *html : args[0] + "/view.html";
  // Only a view page (its first comment, src/view/web/page.html) is
  // replaced, in a results folder too; never the folder's other files.
  checkOutputFile(file, "<!-- Written by predgait (predgait view", "predgait view", true);
  for (const std::string& w : view::writeViewPage(args[0], file, options)) std::cerr << "predgait view: warning: " << w << "\n";
  std::cout << "wrote " << file << "\n";
  return 0;
}

}  // namespace predgait::cli
