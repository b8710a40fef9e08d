#pragma once
// Each mode of the `rubble` program registers itself here; main.cpp only wires them up.
// A command adds its CLI11 subcommand and a callback that sets the exit code.

#include <CLI/CLI.hpp>

#include <map>
#include <string>

#include "rubble/octree/octree.hpp"

namespace rubble::game {

// Where a command's callback leaves the program's exit status.
int& exit_code();

void register_play_command(CLI::App& app);
void register_info_command(CLI::App& app);
void register_render_command(CLI::App& app);

// `--rule exact|study`: the octree subdivision rule, for the modes that build octrees.
inline CLI::Option* add_rule_option(CLI::App* cmd, octree::SubdivisionRule& rule) {
  const std::map<std::string, octree::SubdivisionRule> names{{"exact", octree::SubdivisionRule::Exact},
                                                               {"study", octree::SubdivisionRule::Study}};
  return cmd
      ->add_option("--rule", rule,
                   "octree subdivision rule: exact (a leaf is uniform) or study (the 2011 rule: equal child averages "
                   "make a leaf; lossy, symmetric objects collapse)")
      ->transform(CLI::CheckedTransformer(names))
      ->default_str("exact");
}

// `rubble bench ...`: each benchmark is a subcommand of `bench`.
void register_bench_octree_command(CLI::App& bench);
void register_bench_physics_command(CLI::App& bench);
void register_bench_render_command(CLI::App& bench);

}  // namespace rubble::game
