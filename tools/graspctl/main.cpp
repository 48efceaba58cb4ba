// graspctl: the command-line client and planner front end of graspd.
#include <algorithm>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "analyze_command.hpp"
#include "forces_command.hpp"
#include "plan_command.hpp"
#include "robustness_command.hpp"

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
    "  plan [--table] [--svg FILE] REQUEST|-\n"
    "                   plan a robust grasp posture (two-stage optimisation) for the YAML or JSON\n"
    "                   request and print the plan as JSON, or with --table like the seed's\n"
    "                   Fig. 7.6; --svg draws it. Exit 3 when no feasible posture exists.\n"
    "                   See docs/graspctl-plan.md\n"
    "  robustness [--samples N] [--seed S] [--joint-error-deg E] [--friction-reduction K]\n"
    "             [--table] REQUEST|-\n"
    "                   plan the request, then Monte Carlo over joint errors and friction for the\n"
    "                   plan, its stage-1 posture and the naive closing posture; see\n"
    "                   docs/robustness.md\n"
    "  help             show this text\n";

// The shape of every subcommand: plain flags, flags with a value, then one FILE path or "-".
struct Flags {
  std::vector<std::string> plain, valued;
};

int runSubcommand(const std::string& name, const std::string& usage, int argc, char** argv,
                  const Flags& flags,
                  const std::function<void(const std::string&, const std::string&)>& set,
                  const std::function<int(const std::string&)>& run) {
  auto listed = [](const std::vector<std::string>& list, const std::string& arg) {
    return std::find(list.begin(), list.end(), arg) != list.end();
  };
  std::string source;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << usage;
      return 0;
    }
    try {
      if (listed(flags.plain, arg)) {
        set(arg, "");
        continue;
      }
      if (listed(flags.valued, arg)) {
        if (i + 1 >= argc) throw std::invalid_argument(arg);
        set(arg, argv[++i]);
        continue;
      }
    } catch (const std::exception&) {
      std::cerr << "graspctl " << name << ": " << arg << " needs a valid value\n" << usage;
      return 2;
    }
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
  return run(source);
}

// analyze and forces read a stream; plan and robustness take the path itself (a YAML
// request's folder anchors its relative hand path).
int withStream(const std::string& name, const std::string& source,
               const std::function<int(std::istream&)>& run) {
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
  return runSubcommand(
      "analyze", "usage: graspctl analyze [--no-wrenches] FILE|-\n", argc, argv,
      {{"--no-wrenches"}, {}},
      [&](const std::string&, const std::string&) { options.include_wrenches = false; },
      [&](const std::string& source) {
        return withStream("analyze", source, [&](std::istream& in) {
          return graspd::graspctl::runAnalyze(in, std::cout, std::cerr, options);
        });
      });
}

int forces(int argc, char** argv) {
  auto format = graspd::graspctl::ForcesOutput::Json;
  return runSubcommand(
      "forces", "usage: graspctl forces [--table] FILE|-\n", argc, argv, {{"--table"}, {}},
      [&](const std::string&, const std::string&) {
        format = graspd::graspctl::ForcesOutput::Table;
      },
      [&](const std::string& source) {
        return withStream("forces", source, [&](std::istream& in) {
          return graspd::graspctl::runForces(in, std::cout, std::cerr, format);
        });
      });
}

int plan(int argc, char** argv) {
  graspd::graspctl::PlanOutputOptions options;
  return runSubcommand(
      "plan", "usage: graspctl plan [--table] [--svg FILE] REQUEST|-\n", argc, argv,
      {{"--table"}, {"--svg"}},
      [&](const std::string& flag, const std::string& value) {
        if (flag == "--table") options.table = true;
        if (flag == "--svg") options.svg_path = value;
      },
      [&](const std::string& source) {
        return graspd::graspctl::runPlan(source, std::cout, std::cerr, options);
      });
}

int robustness(int argc, char** argv) {
  graspd::graspctl::RobustnessOptions options;
  return runSubcommand(
      "robustness",
      "usage: graspctl robustness [--samples N] [--seed S] [--joint-error-deg E]\n"
      "                           [--friction-reduction K] [--table] REQUEST|-\n",
      argc, argv,
      {{"--table"}, {"--samples", "--seed", "--joint-error-deg", "--friction-reduction"}},
      [&](const std::string& flag, const std::string& value) {
        if (flag == "--table") options.table = true;
        if (flag == "--samples") {
          options.samples = std::stoi(value);
          if (options.samples < 1) throw std::invalid_argument(flag);
        }
        if (flag == "--seed") options.rng_seed = std::stoull(value);
        if (flag == "--joint-error-deg") options.joint_error_deg = std::stod(value);
        if (flag == "--friction-reduction") options.friction_reduction = std::stod(value);
      },
      [&](const std::string& source) {
        return graspd::graspctl::runRobustness(source, std::cout, std::cerr, options);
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
  if (command == "plan") return plan(argc, argv);
  if (command == "robustness") return robustness(argc, argv);
  if (command == "help" || command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "graspctl: unknown command \"" << command << "\"\n" << kUsage;
  return 2;
}
