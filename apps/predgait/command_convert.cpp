// predgait convert IN.osim OUT.urdf [--ignore NAME ...]: imports an OpenSim
// model and writes the equivalent predgait model file (URDF + predgait
// extensions). predgait convert MODEL OUT.osim: exports a model (a predgait
// model file, or an .osim) as an OpenSim 4 model. Either way the written
// file is read back and built before the command reports success, so a
// converted file always loads.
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

namespace predgait::cli {

int runConvert(const Args& given) {
  Args args = given;
  if (takeFlag(args, "--help") || takeFlag(args, "-h")) {
    std::cout << "usage: predgait convert IN.osim OUT.urdf [--ignore NAME ...]\n"
                 "       predgait convert MODEL OUT.osim [--ignore NAME ...]\n"
                 "  Writes an OpenSim model as a predgait model file, leaving out the named components\n"
                 "  (docs/opensim-import.md); or a model (.urdf or .osim) as an OpenSim 4 model\n"
                 "  (docs/opensim-import.md, \"Export\"). OUT must not be IN.\n";
    return 0;
  }
  OsimImportOptions options;
  options.ignore = takeRepeatedOption(args, "--ignore");
  if (args.size() != 2) {
    std::cerr << "usage: predgait convert IN.osim OUT.urdf [--ignore NAME ...]\n";
    return 2;
  }
  // Before anything is read: the output must not be the input (by any
  // name, a link included), or a typo replaces the OpenSim model.
  std::error_code ec;
  if (args[0] == args[1] || std::filesystem::equivalent(args[0], args[1], ec))
    throw Error(args[1] + ": is the input model itself; refusing to overwrite it (choose another output name)");
  if (std::filesystem::is_directory(args[1], ec)) throw Error(args[1] + ": is a folder; give the output file's name");
  const bool toOsim = text::endsWith(args[1], ".osim"), fromOsim = text::endsWith(args[0], ".osim");
  if (!toOsim && !fromOsim) throw Error(args[0] + ": convert reads an .osim model, or writes one (OUT.osim)");
  if (!fromOsim && !options.ignore.empty())
    throw Error("--ignore leaves out components of an .osim model; " + args[0] + " is a predgait model file");
  const ModelSpec spec = fromOsim ? importOsimFile(args[0], options) : parseModelFile(args[0]);
  const Model model(spec);  // refuse what would not load
  std::unique_ptr<Model> written;
  if (toOsim) {
    // Read back through the importer before anything is written.
    const std::string osim = exportOsimString(spec);
    written = std::make_unique<Model>(importOsimString(osim, args[1]));
    writeFileAtomically(args[1], osim);
  } else {
    writeModelFile(spec, args[1]);
    written = std::make_unique<Model>(parseModelFile(args[1]));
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
