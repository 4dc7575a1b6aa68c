// "did you mean": the nearest of the names a key or value could have been, for error messages.
#pragma once

#include <string>
#include <vector>

namespace hunt {

// The closest candidate by edit distance, or "" when none is close enough to suggest.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace hunt
