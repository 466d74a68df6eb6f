#include "crossval/sweep_spec.hpp"

#include <array>

namespace stiffx::crossval {

namespace {

constexpr std::array<const char*, kSweepIndexCount> kIndexNames = {
    "eig_min", "eig_max", "eig_t_min", "eig_t_max",     "eig_r_min",    "eig_r_max",
    "ksi",     "tlsi",    "tasi",      "asi_integrand", "csi_integrand"};
constexpr std::array<const char*, kProfileQuantityCount> kProfileNames = {
    "path_asi", "path_csi", "path_tlsi", "path_tasi", "path_ksi"};

}  // namespace

const char* to_string(SweepIndex i) {
  return kIndexNames[static_cast<std::size_t>(i)];
}

std::optional<SweepIndex> parse_sweep_index(const std::string& name) {
  for (std::size_t i = 0; i < kIndexNames.size(); ++i)
    if (name == kIndexNames[i]) return static_cast<SweepIndex>(i);
  return std::nullopt;
}

const char* to_string(ProfileQuantity q) {
  return kProfileNames[static_cast<std::size_t>(q)];
}

std::optional<ProfileQuantity> parse_profile_quantity(const std::string& name) {
  for (std::size_t i = 0; i < kProfileNames.size(); ++i)
    if (name == kProfileNames[i]) return static_cast<ProfileQuantity>(i);
  return std::nullopt;
}

}  // namespace stiffx::crossval
