// "Did you mean ...?" for typos in lesson files: the accepted name closest to a rejected one.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// "did you mean 'title'? " when one of candidates is within two edits of name (the closest, the
// first of equals), else "". Meant to open the parenthesis of a message: "(did you mean ...? accepted: ...)".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

// The same for a key of the lab (a state, highlight or check key): for a key the lab has renamed
// (core's renamed_key), what it is now, "light.position" -> "renamed: ...; "; else did_you_mean.
std::string key_suggestion(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace shadelab
