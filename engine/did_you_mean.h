// "did you mean": the nearest of the names a key or value could have been, for error messages.
#pragma once

#include <string>
#include <vector>

namespace hunt {

// The closest candidate by edit distance, or "" when none is close enough to suggest.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

// "unknown NOUN 'name'OWNER" and then a did-you-mean among `allowed`, or the list of them
// ("unknown parameter 'tau' of team strategy 'greedy', did you mean 'tau_deg'?").
std::string unknown_problem(const std::string& name, const std::vector<std::string>& allowed,
                            const std::string& noun, const std::string& owner);

// "a, b, c"
std::string join_names(const std::vector<std::string>& names);

}  // namespace hunt
