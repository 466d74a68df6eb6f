#include "crossval/apps/cli_help.hpp"

#include "crossval/sweep_digest.hpp"

namespace stiffx::crossval {

std::string version_text() {
  return std::string("stiffx ") + stiffx_version() + "\ncommit " + stiffx_commit();
}

void show_defaults(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (o->get_type_size() == 0 || o->get_positional() || o->get_required()) continue;
    const std::string& desc = o->get_description();
    if (desc.find("default:") != std::string::npos) continue;
    o->capture_default_str();
    const std::string value = o->get_default_str();
    o->default_str("");  // shown once, in the description, not also as TYPE=value
    if (!value.empty() && value != "[]") o->description(desc + " (default: " + value + ")");
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) show_defaults(*sub);
}

}  // namespace stiffx::crossval
