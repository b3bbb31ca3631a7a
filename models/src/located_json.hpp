// JSON parsing for the model and targets readers: nlohmann's DOM, but stricter and located. A key
// given twice in one object is an error (nlohmann would keep the last value silently), so is
// nesting deeper than kMaxJsonDepth, and every error says where it is: the item of the document's
// top-level list ("joint 3", "target 2") and the field within it as a JSON path ("omega[1]",
// "pose[0][3]").
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace screwik {

// Arrays and objects nest at most this deep (the document itself is level 1): far beyond any
// model or targets file, and shallow enough for every recursive walk of the DOM.
inline constexpr std::size_t kMaxJsonDepth = 256;

struct LocatedJson {
  nlohmann::json document;  // null on error
  std::string error;        // empty on success; else what is wrong, naming the field
  std::string item;         // on error: "joint 3" (item_label and index) or "" (top level)
};

// Reads one item of the top-level list (its 0-based index) as soon as it is parsed; what it throws
// ends the parse and reaches the caller.
using JsonItemReader = std::function<void(const nlohmann::json& item, std::size_t index)>;

// Parses `text`; `list_key` names the top-level list whose items are labelled `item_label` 1, 2, …
// With `on_item`, each item of that list is handed to it as soon as it is parsed and is then left
// out of the document (null in its place), so that a long list is never held whole.
LocatedJson parse_located_json(std::string_view text, std::string_view list_key,
                               std::string_view item_label, const JsonItemReader& on_item = {});

// `value` as compact JSON for an error message, cut to about `max_chars` characters ("..." marks
// the cut), without recursion: a value nested deeply or holding a long list stays a short line.
std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars = 80);

}  // namespace screwik
