// predgait convert IN.osim OUT.urdf [--ignore NAME ...]: imports an OpenSim
// model and writes the equivalent predgait model file (URDF + predgait
// extensions). predgait convert MODEL OUT.osim: exports a model (a predgait
// model file, or an .osim) as an OpenSim 4 model. The format is OUT's
// extension. Either way the text is read back and built before it is
// written, so a converted file always loads; OUT is replaced only if
// convert wrote it (cli::checkOutputFile).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/opensim/osim_exporter.hpp"
#include "predgait/opensim/osim_importer.hpp"
#include "predgait/run/model_file.hpp"

namespace predgait::cli {

namespace {
const char* kConvertUsage =
    "usage: predgait convert IN.osim OUT.urdf [--ignore NAME ...]\n"
    "       predgait convert MODEL OUT.osim [--ignore NAME ...]\n";
}  // namespace

int runConvert(const Args& given) {
  Args args = given;
  if (printedHelp(args, kConvertUsage,
                  "  Writes an OpenSim model as a predgait model file, leaving out the named components\n"
                  "  (docs/opensim-import.md); or a model (.urdf or .osim) as an OpenSim 4 model\n"
                  "  (docs/opensim-import.md, \"Export\"). The format is OUT's extension (.urdf or .osim).\n"
                  "  OUT must not be IN, nor a file convert did not write, nor a file of a results folder.\n"))
    return 0;
  OsimImportOptions options;
  options.ignore = takeRepeatedOption(args, "--ignore");
  requireArguments(args, {"IN", "OUT"}, kConvertUsage);
  // Before anything is read: the output must not be the input (by any
  // name, a link included), or a typo replaces the OpenSim model.
  std::error_code ec;
  if (args[0] == args[1] || std::filesystem::equivalent(args[0], args[1], ec))
    throw Error(args[1] + ": is the input model itself; refusing to overwrite it (choose another output name)");
  // The output format is OUT's extension, nothing else.
  std::string extension = std::filesystem::path(args[1]).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".osim" && extension != ".urdf")
    throw UsageError(args[1] + ": " +
                     (extension.empty() ? std::string("has no extension") : "unknown output format \"" + extension + "\"") +
                     "; convert writes OUT.urdf (a predgait model file) or OUT.osim (an OpenSim 4 model)\n" + kConvertUsage);
  const bool toOsim = extension == ".osim", fromOsim = run::modelFileFormat(args[0]) == run::ModelFileFormat::Osim;
  if (!toOsim && !fromOsim) throw Error(args[0] + ": convert reads an .osim model, or writes one (OUT.osim)");
  if (!fromOsim && !options.ignore.empty())
    throw Error("--ignore leaves out components of an .osim model; " + args[0] + " is a predgait model file");
  // Only a file convert wrote (its first comment) is replaced.
  checkOutputFile(args[1], toOsim ? "<!-- Written by predgait (predgait convert)" : "<!-- predgait model file, written by predgait",
                  "predgait convert");
  const ModelSpec spec = fromOsim ? importOsimFile(args[0], options) : parseModelFile(args[0]);
  const Model model(spec);  // refuse what would not load
  std::unique_ptr<Model> written;
  if (toOsim) {
    // Read back through the importer before anything is written.
    const std::string osim = exportOsimString(spec);
    written = std::make_unique<Model>(importOsimString(osim, args[1]));
    writeFileAtomically(args[1], osim);
  } else {
    const std::string urdf = writeModelString(spec);
    written = std::make_unique<Model>(parseModelString(urdf, args[1]));
    writeFileAtomically(args[1], urdf);
  }
  std::cout << "wrote " << args[1] << ": model " << written->name() << ", " << written->numCoordinates()
            << " coordinates, " << written->bodies().size() - 1 << " bodies (" << written->totalMass() << " kg), "
            << spec.muscles.size() << " muscles, " << spec.contacts.size() << " contacts, " << spec.motors.size()
            << " motors\n";
  for (const IgnoredComponentSpec& c : spec.ignoredComponents)
    std::cout << "left out: " << c.type << " " << c.name << " (" << c.source << "): " << c.reason << "\n";
  return 0;
}

}  // namespace predgait::cli
