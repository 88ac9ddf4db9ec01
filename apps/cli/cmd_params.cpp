// `turf params [SECTION] [--markdown]`: every declared parameter (issue 8 item 6) with its kind,
// unit, range, default and one line of documentation, straight from the schemas the loader and
// --planner-param use, so the listing cannot drift from what is accepted.
#include <cstdio>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/agents/agent.hpp"
#include "turf/scenarios/match.hpp"
#include "turf/scenarios/movers.hpp"
#include "turf/world/world_params.hpp"

namespace turf::cli {
namespace {

struct Section {
  std::string name;                     // YAML path of the section
  std::vector<core::ParamInfo> params;  // its declarations
};

std::vector<Section> sections() {
  std::vector<Section> out;
  out.push_back({"agent", agents::agentParamSchema().describe()});
  out.push_back({"episode", scenarios::episodeParamSchema().describe()});
  out.push_back({"field", world::fieldParamSchema().describe()});
  out.push_back({"posts[] / post_defaults", world::postParamSchema().describe()});
  out.push_back({"ball", world::ballSpecParamSchema().describe()});
  out.push_back({"physics", world::physicsParamSchema().describe()});
  out.push_back({"dynamics (robots of the dynamic tier)", world::dynamicsParamSchema().describe()});
  out.push_back({"camera (realism switches over `preset: ideal | realistic`)",
                 world::cameraRealismParamSchema().describe()});
  out.push_back({"walk_realism (kinematic robots; or ideal | realistic)",
                 world::walkRealismParamSchema().describe()});
  out.push_back({"latency (or none | realistic)", world::latencyParamSchema().describe()});
  out.push_back({"match.rules", scenarios::matchRulesParamSchema().describe()});
  out.push_back({"movers[]", scenarios::moverParamSchema().describe()});
  for (const auto& e : agents::plannerRegistry().entries())
    out.push_back({"agent.planner_params (planner " + e.name + ")", e.params});
  return out;
}

std::string rangeText(const core::ParamInfo& p) {
  switch (p.kind) {
    case core::ParamKind::Bool:
      return "true/false";
    case core::ParamKind::Choice: {
      std::string s;
      for (const auto& c : p.choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }
    default:
      return core::formatNumber(p.min) + ".." + core::formatNumber(p.max);
  }
}

void print(const std::string& only, bool markdown) {
  bool any = false;
  for (const Section& s : sections()) {
    if (!only.empty() && s.name.rfind(only, 0) != 0) continue;
    any = true;
    if (markdown) {
      std::printf("\n#### `%s`\n\n| key | unit | range | default | what |\n|---|---|---|---|---|\n",
                  s.name.c_str());
    } else {
      std::printf("\n%s:\n", s.name.c_str());
    }
    if (s.params.empty()) std::printf(markdown ? "| (none) | | | | |\n" : "  (no parameters)\n");
    for (const core::ParamInfo& p : s.params) {
      if (markdown) {
        std::printf("| `%s` | %s | %s | %s | %s |\n", p.key.c_str(), p.unit.c_str(),
                    rangeText(p).c_str(), p.default_text.c_str(), p.doc.c_str());
      } else {
        std::printf("  %-34s %-8s %-22s default %-8s %s\n", p.key.c_str(), p.unit.c_str(),
                    rangeText(p).c_str(), p.default_text.c_str(), p.doc.c_str());
      }
    }
  }
  if (!any) throw core::ConfigError("turf params: no section starts with '" + only + "'");
}

}  // namespace

void addParamsCommand(CLI::App& app) {
  auto only = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "params",
      "List every scenario parameter: key, unit, allowed range, default and what it does "
      "(the same declarations the loader and --planner-param check against).\n"
      "Example: turf params agent.planner_params");
  cmd->add_option("section", *only, "Only sections whose path starts with this");
  cmd->add_flag("--markdown", *markdown, "Markdown tables (as in the README)");
  cmd->callback([only, markdown] { print(*only, *markdown); });
}

}  // namespace turf::cli
