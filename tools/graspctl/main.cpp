// graspctl: the command-line client and planner front end of graspd.
#include <fstream>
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

int analyze(int argc, char** argv) {
  graspd::graspctl::AnalyzeOutputOptions options;
  std::string source;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << "usage: graspctl analyze [--no-wrenches] FILE|-\n";
      return 0;
    }
    if (arg == "--no-wrenches") {
      options.include_wrenches = false;
    } else if (source.empty() && (arg == "-" || arg[0] != '-')) {
      source = arg;
    } else {
      std::cerr << "graspctl analyze: unexpected argument \"" << arg
                << "\"\nusage: graspctl analyze [--no-wrenches] FILE|-\n";
      return 2;
    }
  }
  if (source.empty()) {
    std::cerr << "usage: graspctl analyze [--no-wrenches] FILE|-\n";
    return 2;
  }
  if (source == "-") return graspd::graspctl::runAnalyze(std::cin, std::cout, std::cerr, options);
  std::ifstream file(source);
  if (!file) {
    std::cerr << "graspctl analyze: " << source << ": cannot open file\n";
    return 1;
  }
  return graspd::graspctl::runAnalyze(file, std::cout, std::cerr, options);
}

int forces(int argc, char** argv) {
  constexpr const char* usage = "usage: graspctl forces [--table] FILE|-\n";
  auto format = graspd::graspctl::ForcesOutput::Json;
  std::string source;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << usage;
      return 0;
    }
    if (arg == "--table") {
      format = graspd::graspctl::ForcesOutput::Table;
    } else if (source.empty() && (arg == "-" || arg[0] != '-')) {
      source = arg;
    } else {
      std::cerr << "graspctl forces: unexpected argument \"" << arg << "\"\n" << usage;
      return 2;
    }
  }
  if (source.empty()) {
    std::cerr << usage;
    return 2;
  }
  if (source == "-") return graspd::graspctl::runForces(std::cin, std::cout, std::cerr, format);
  std::ifstream file(source);
  if (!file) {
    std::cerr << "graspctl forces: " << source << ": cannot open file\n";
    return 1;
  }
  return graspd::graspctl::runForces(file, std::cout, std::cerr, format);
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
