// predgait convert IN.osim OUT.urdf [--ignore NAME ...]: imports an OpenSim
// model and writes the equivalent predgait model file (URDF + predgait
// extensions). The written file is read back and built before the command
// reports success, so a converted file always loads.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/opensim/osim_importer.hpp"

namespace predgait::cli {

int runConvert(const Args& given) {
  Args args = given;
  if (takeFlag(args, "--help") || takeFlag(args, "-h")) {
    std::cout << "usage: predgait convert IN.osim OUT.urdf [--ignore NAME ...]\n"
                 "  Writes an OpenSim model as a predgait model file, leaving out the named components\n"
                 "  (docs/opensim-import.md). OUT must not be IN.\n";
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
  const ModelSpec spec = importOsimFile(args[0], options);
  const Model model(spec);  // refuse what would not load
  writeModelFile(spec, args[1]);
  const Model written(parseModelFile(args[1]));
  std::cout << "wrote " << args[1] << ": model " << written.name() << ", " << written.numCoordinates()
            << " coordinates, " << written.bodies().size() - 1 << " bodies (" << written.totalMass() << " kg), "
            << spec.muscles.size() << " muscles, " << spec.contacts.size() << " contacts, " << spec.motors.size()
            << " motors\n";
  for (const IgnoredComponentSpec& c : spec.ignoredComponents)
    std::cout << "left out: " << c.type << " " << c.name << " (" << c.source << "): " << c.reason << "\n";
  return 0;
}

}  // namespace predgait::cli
