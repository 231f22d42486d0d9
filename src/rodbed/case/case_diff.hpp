// Comparing two resolved cases key by key (e.g. what a sweep point ran with against what the
// sweep would run now).
#pragma once

#include <string>
#include <vector>

#include "rodbed/case/case.hpp"

namespace rodbed {

struct CaseDifference {
  std::string key;  // full path; list entries as particles[0].count
  std::string was;  // the value as the case file writes it
  std::string now;
};

// Every key whose value differs between WAS and NOW, in schema order; a list of another length
// is one difference named by the list ("particles", "3 entries" -> "2 entries").
std::vector<CaseDifference> case_differences(const Case& was, const Case& now);

// "key was -> now, ..." for messages.
std::string describe_differences(const std::vector<CaseDifference>& diffs);

}  // namespace rodbed
