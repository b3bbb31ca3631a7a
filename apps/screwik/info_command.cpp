// `screwik info --robot R [--base B] [--tip T] [--format text|json]`: the model's tree (links,
// joints, types, axes, limits, rest values), the chain taken (dof, length unit, L, λ) and the
// leaf links below the base, the tips a chain can end at. Without --tip on a URDF whose base has
// several leaves no chain is taken, and the tree and leaves are printed alone.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "robot_option.hpp"
#include "screwik/error.hpp"
#include "screwik/robot_info.hpp"
#include "screwik/urdf.hpp"

namespace screwik::cli {
namespace {

using nlohmann::json;

struct InfoOptions {
  RobotOption robot;
  std::string format = "text";
};

std::string numbers(const json& values) {
  std::ostringstream out;
  out << "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out << (i ? ", " : "") << values[i].get<double>();
  }
  out << "]";
  return out.str();
}

std::string names(const json& values) {
  std::string out;
  for (const json& v : values) out += (out.empty() ? "" : ", ") + v.get<std::string>();
  return out;
}

void print_text(const json& info) {
  const std::string unit = info["length_unit"].get<std::string>();
  std::cout << "robot '" << info["name"].get<std::string>() << "' (lengths in "
            << (unit.empty() ? "unspecified units" : unit) << "): " << info["links"].size()
            << " links, " << info["joints"].size() << " joints\n\nlinks (parent joint):\n";
  for (const json& l : info["links"]) {
    std::cout << "  " << l["name"].get<std::string>() << " ("
              << (l["parent_joint"].is_null() ? "root" : l["parent_joint"].get<std::string>())
              << ")\n";
  }
  std::cout << "\njoints:\n";
  for (const json& j : info["joints"]) {
    std::cout << "  " << j["name"].get<std::string>() << ": " << j["type"].get<std::string>()
              << ", " << j["parent"].get<std::string>() << " -> " << j["child"].get<std::string>();
    if (!j["axis"].is_null()) std::cout << ", axis " << numbers(j["axis"]);
    if (!j["limits"].is_null()) std::cout << ", limits " << numbers(j["limits"]);
    if (!j["chain_index"].is_null()) {
      std::cout << ", chain joint " << j["chain_index"].get<int>() + 1;
    } else if (!j["rest"].is_null()) {
      std::cout << ", held at rest " << j["rest"].get<double>();
    }
    std::cout << "\n";
  }
  for (const json& note : info["notes"]) std::cout << "note: " << note.get<std::string>() << "\n";
  const json& chain = info["chain"];
  std::cout << "\n";
  if (chain.is_null()) {
    std::cout << "chain: none taken (no --tip given and the base has " << info["leaves"].size()
              << " leaf links below it)\n";
  } else {
    std::cout << "chain: " << chain["base"].get<std::string>() << " -> "
              << chain["tip"].get<std::string>() << ", " << chain["dof"].get<int>() << " dof ("
              << names(chain["joints"]) << ")\n"
              << "length scale L = " << chain["length_scale"].get<double>() << " " << unit
              << ", lambda = " << chain["lambda"].get<double>() << "\n"
              << "tool offset " << numbers(chain["tool"]) << ", base pose "
              << numbers(chain["base_pose"]) << " (x y z qw qx qy qz)\n";
  }
  std::cout << "leaves (tips for --tip): " << names(info["leaves"]) << "\n";
}

// Without --tip, a URDF whose base has several leaves has no chain: its tree alone.
std::string tree_only_info(const RobotOption& option) {
  const KinematicTree tree = load_urdf_tree(option.robot);
  int base = 0;
  if (!option.base.empty()) {
    base = -1;
    for (std::size_t l = 0; l < tree.links.size(); ++l) {
      if (tree.links[l].name == option.base) base = static_cast<int>(l);
    }
    if (base < 0) throw InputError("no link named '" + option.base + "' (the base link)");
  }
  if (leaves_below(tree, base).size() < 2) return "";
  return tree_info_json(option.robot, "m", tree, base);
}

int run_info(const InfoOptions& options) {
  std::string text;
  try {
    text = robot_info_json(options.robot.load());
  } catch (const ModelError&) {
    if (!options.robot.tip.empty() || !urdf_support_built()) throw;
    std::string tree;
    try {
      tree = tree_only_info(options.robot);
    } catch (const std::exception&) {  // not a URDF, or one that cannot load: the first error
    }
    if (tree.empty()) throw;
    text = tree;
  }
  if (options.format == "json") {
    std::cout << text << "\n";
  } else {
    print_text(json::parse(text));
  }
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = app.add_subcommand(
      "info", "the model's links and joints, the chain taken, and the leaf links to pick a tip");
  options->robot.add_to(*command);
  command->add_option("--format", options->format, "text or json")
      ->check(CLI::IsMember({"text", "json"}));
  command->callback([options, &exit_code] { exit_code = run_info(*options); });
}

}  // namespace screwik::cli
