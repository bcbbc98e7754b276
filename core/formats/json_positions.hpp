#pragma once
// nlohmann::json keeps no source positions, so messages about a bad element of a long array
// would only say "Samples[812]". This light scanner finds where each element of the first array
// under a key begins, so the message can name the line and column instead.
#include <cstddef>
#include <string_view>
#include <vector>

namespace divenav {

// Byte offsets of the elements of the array value of the first `"key":` in `text`; empty when
// there is no such array. Strings and nesting are honoured; the text is assumed to parse.
[[nodiscard]] std::vector<std::size_t> json_array_element_offsets(std::string_view text,
                                                                  std::string_view key);

}  // namespace divenav
