#include "lessons/suggest.h"

#include "core/params.h"

#include <algorithm>
#include <numeric>

namespace shadelab {

// Levenshtein distance: insertions, deletions and substitutions.
static std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
    constexpr std::size_t kMaxEdits = 2;
    const std::string* best = nullptr;
    std::size_t best_distance = kMaxEdits + 1;
    for (const std::string& candidate : candidates) {
        const std::size_t distance = edit_distance(name, candidate);
        if (distance < best_distance && distance < candidate.size()) {
            best = &candidate;
            best_distance = distance;
        }
    }
    return best ? "did you mean '" + *best + "'? " : "";
}

std::string key_suggestion(std::string_view name, const std::vector<std::string>& candidates) {
    if (const auto renamed = renamed_key(name)) return *renamed + "; ";
    return did_you_mean(name, candidates);
}

}  // namespace shadelab
