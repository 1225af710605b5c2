#include "lost/core/params.hpp"

namespace lost::core {

std::string_view to_string(MergePolicy p) {
  switch (p) {
    case MergePolicy::optimistic: return "optimistic";
    case MergePolicy::pessimistic: return "pessimistic";
    case MergePolicy::none: return "none";
  }
  return "unknown";
}

std::optional<MergePolicy> merge_policy_from_string(std::string_view s) {
  if (s == "optimistic") return MergePolicy::optimistic;
  if (s == "pessimistic") return MergePolicy::pessimistic;
  if (s == "none") return MergePolicy::none;
  return std::nullopt;
}

}  // namespace lost::core
