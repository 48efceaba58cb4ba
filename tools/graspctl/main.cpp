// graspctl: the command-line client and planner front end of graspd.
#include <fstream>
#include <functional>
#include <iostream>
#include <string>

#include "analyze_command.hpp"
#include "forces_command.hpp"

namespace {

constexpr const char* kUsage =
    "usage: graspctl <command> [arguments]\n"
    "\n"
    "commands:\n"
    "  analyze [--no-wrenches] FILE|-\n"
    "                   analyse the grasp described by a JSON document (a file, or - for standard\n"
    "                   input) and print the analysis as JSON; --no-wrenches leaves out the list "
    "of\n"
    "                   primitive wrenches. See docs/graspctl-analyze.md\n"
    "  forces [--table] FILE|-\n"
    "                   robust internal forces for a held object (JSON in, JSON out, or with\n"
    "                   --table a per-joint torque summary); see docs/graspctl-forces.md\n"
    "  help             show this text\n";

using Runner = std::function<int(std::istream&)>;

// The shared shape of a subcommand: flags (each sets something), then one FILE or "-".
int runCommand(const std::string& name, const std::string& usage, int argc, char** argv,
               const std::function<bool(const std::string&)>& take_flag, const Runner& run) {
  std::string source;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << usage;
      return 0;
    }
    if (take_flag(arg)) continue;
    if (source.empty() && (arg == "-" || arg[0] != '-')) {
      source = arg;
      continue;
    }
    std::cerr << "graspctl " << name << ": unexpected argument \"" << arg << "\"\n" << usage;
    return 2;
  }
  if (source.empty()) {
    std::cerr << usage;
    return 2;
  }
  if (source == "-") return run(std::cin);
  std::ifstream file(source);
  if (!file) {
    std::cerr << "graspctl " << name << ": " << source << ": cannot open file\n";
    return 1;
  }
  return run(file);
}

int analyze(int argc, char** argv) {
  graspd::graspctl::AnalyzeOutputOptions options;
  return runCommand(
      "analyze", "usage: graspctl analyze [--no-wrenches] FILE|-\n", argc, argv,
      [&](const std::string& flag) {
        if (flag != "--no-wrenches") return false;
        options.include_wrenches = false;
        return true;
      },
      [&](std::istream& in) {
        return graspd::graspctl::runAnalyze(in, std::cout, std::cerr, options);
      });
}

int forces(int argc, char** argv) {
  auto format = graspd::graspctl::ForcesOutput::Json;
  return runCommand(
      "forces", "usage: graspctl forces [--table] FILE|-\n", argc, argv,
      [&](const std::string& flag) {
        if (flag != "--table") return false;
        format = graspd::graspctl::ForcesOutput::Table;
        return true;
      },
      [&](std::istream& in) {
        return graspd::graspctl::runForces(in, std::cout, std::cerr, format);
      });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  if (command == "analyze") return analyze(argc, argv);
  if (command == "forces") return forces(argc, argv);
  if (command == "help" || command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "graspctl: unknown command \"" << command << "\"\n" << kUsage;
  return 2;
}
