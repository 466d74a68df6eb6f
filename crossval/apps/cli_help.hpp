#pragma once
/// \file
/// The command line's self-description: `stiffx --version` and the defaults shown in `--help`.
#include <CLI/CLI.hpp>

#include <string>

namespace stiffx::crossval {

/// `stiffx --version`: "stiffx <version>\ncommit <commit>" (crossval/sweep_digest.hpp's
/// stiffx_version() and stiffx_commit(), the identity the sweep parts and the .vtu files carry).
std::string version_text();

/// Appends "(default: <value>)" to the description of every option of `app` and of its
/// subcommands (recursively) that has a default: not flags, positionals or required options,
/// not an empty default (nor an empty list), and not options whose description already states it
/// ("default:").
void show_defaults(CLI::App& app);

}  // namespace stiffx::crossval
