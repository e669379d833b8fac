// SPDX-License-Identifier: Apache-2.0
// src/scene/suggest.hpp — "did you mean" for misspelt names, and long names shortened for messages.
//
// The distance is the optimal string alignment distance (insert, delete, substitute, swap
// adjacent; Damerau 1964 without repeated transpositions). Only distances up to 2 are ever used,
// so it is computed banded (Ukkonen 1985): cells with |i - j| > 2 cannot lie on a path of cost
// <= 2 and are never visited, and the scan stops as soon as a whole row exceeds 2. Words longer
// than kMaxSuggestedWord bytes get no suggestion at all. Together these keep the work per
// candidate at most 5 * (kMaxSuggestedWord + 1) cells whatever the input, so one unknown
// megabyte-long key costs no more than a short one.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace lanecast::scene {

inline constexpr std::size_t kMaxSuggestedWord = 64;  // longer words get no suggestion
inline constexpr std::size_t kMaxSuggestDistance = 2;
inline constexpr std::size_t kMaxQuotedName = 64;  // bytes of a name quoted in a message

// The OSA distance of a and b if it is <= kMaxSuggestDistance, else kMaxSuggestDistance + 1.
// `cells`, when given, is increased by the number of table cells computed.
inline std::size_t bounded_edit_distance(std::string_view a, std::string_view b, std::size_t* cells = nullptr) {
    constexpr std::size_t k = kMaxSuggestDistance, over = k + 1;
    if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > k) return over;
    if (a.size() > kMaxSuggestedWord || b.size() > kMaxSuggestedWord) return over;
    // Three rows of the (a.size()+1) x (b.size()+1) table; cells outside the band hold `over`.
    constexpr std::size_t kWidth = kMaxSuggestedWord + 1;
    std::array<std::size_t, kWidth> before{}, prev{}, cur{};
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = std::min(j, over);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur.fill(over);
        if (i <= k) cur[0] = i;
        const std::size_t lo = i > k ? i - k : 1, hi = std::min(b.size(), i + k);
        std::size_t row_min = cur[0];
        for (std::size_t j = lo; j <= hi; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            std::size_t d = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d = std::min(d, before[j - 2] + 1);
            cur[j] = std::min(d, over);
            row_min = std::min(row_min, cur[j]);
        }
        if (cells != nullptr) *cells += hi >= lo ? hi - lo + 1 : 0;
        if (row_min > k) return over;  // no later row can get back to <= k (nor a swap from the row before)
        before = prev;
        prev = cur;
    }
    return prev[b.size()];
}

// ", did you mean 'x'?" for the first closest candidate within distance 2 (and closer than
// the word's own length, so "x" does not suggest "ka"), else "".
template <class Candidates>
std::string suggestion(std::string_view word, const Candidates& candidates, std::size_t* cells = nullptr) {
    if (word.size() > kMaxSuggestedWord) return {};
    std::size_t best = kMaxSuggestDistance + 1;
    std::string_view pick;
    for (const auto& c : candidates) {
        const std::string_view cv(c);
        const std::size_t d = bounded_edit_distance(word, cv, cells);
        if (d < best && d < std::max(word.size(), cv.size())) best = d, pick = cv;
    }
    return pick.empty() ? std::string() : ", did you mean '" + std::string(pick) + "'?";
}

// A name as quoted in a message: names over kMaxQuotedName bytes are cut there (never inside a
// UTF-8 sequence) and end in "...", so a megabyte-long key gives a short message.
inline std::string shortened(std::string_view name) {
    if (name.size() <= kMaxQuotedName) return std::string(name);
    std::size_t cut = kMaxQuotedName;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0u) == 0x80u) --cut;
    return std::string(name.substr(0, cut)) + "...";
}

}  // namespace lanecast::scene
