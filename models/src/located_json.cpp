#include "located_json.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace screwik {
namespace {

using nlohmann::json;

// `text` cut to `max_chars` and "..." when longer; never inside a UTF-8 character.
std::string cut_short(std::string text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  std::size_t cut = max_chars;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  text.resize(cut);
  return text + "...";
}

// nlohmann's DOM builder, keeping the path of the value being read, so that a value the parser
// rejects (1e400, which no double holds, or a syntax error) is reported with the item and field.
class LocatingParser {
 public:
  LocatingParser(json& result, std::string_view list_key, std::string_view item_label,
                 const JsonItemReader& on_item)
      : result_(result),
        dom_(result),
        list_key_(list_key),
        item_label_(item_label),
        on_item_(on_item) {}

  bool null() {
    value();
    return finished(dom_.null());
  }
  bool boolean(bool x) {
    value();
    return finished(dom_.boolean(x));
  }
  bool number_integer(json::number_integer_t x) {
    value();
    return finished(dom_.number_integer(x));
  }
  bool number_unsigned(json::number_unsigned_t x) {
    value();
    return finished(dom_.number_unsigned(x));
  }
  bool number_float(json::number_float_t x, const json::string_t& s) {
    value();
    return finished(dom_.number_float(x, s));
  }
  bool string(json::string_t& x) {
    value();
    return finished(dom_.string(x));
  }
  bool binary(json::binary_t& x) {
    value();
    return finished(dom_.binary(x));
  }
  bool start_object(std::size_t n) {
    value();
    path_.push_back({false, 0, "", {}});
    return !too_deep() && dom_.start_object(n);
  }
  // A key given twice in one object stops the parse: nlohmann would keep the last value silently.
  bool key(json::string_t& k) {
    Level& level = path_.back();
    if (std::find(level.keys.begin(), level.keys.end(), k) != level.keys.end()) {
      level.key = k;
      where_ = describe_path();
      duplicate_ = true;
      return false;
    }
    level.keys.push_back(k);
    level.key = k;
    return dom_.key(k);
  }
  bool end_object() {
    path_.pop_back();
    return finished(dom_.end_object());
  }
  bool start_array(std::size_t n) {
    value();
    path_.push_back({true, 0, "", {}});
    return !too_deep() && dom_.start_array(n);
  }
  bool end_array() {
    path_.pop_back();
    return finished(dom_.end_array());
  }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) {
    where_ = describe_path();
    return dom_.parse_error(position, token, e);
  }

  // Whether the parse stopped at a key given twice in one object (where() and field() name it).
  bool duplicate() const { return duplicate_; }
  // Whether it stopped at an array or object nested deeper than kMaxJsonDepth (where() names it).
  bool nested_too_deep() const { return nested_too_deep_; }
  // "joint 3" for a value inside the third item of the list, "" at the top level.
  const std::string& where() const { return where_.first; }
  // The field within it, as a JSON path: "omega[1]", "home[0][3]", or "".
  const std::string& field() const { return where_.second; }

 private:
  struct Level {
    bool array;
    std::size_t values;             // values started so far in this array
    std::string key;                // the key last read in this object
    std::vector<std::string> keys;  // every key read in this object
  };

  void value() {
    if (!path_.empty() && path_.back().array) ++path_.back().values;
  }

  // After an array or object has started: whether it lies deeper than kMaxJsonDepth. The item is
  // named, not the field: its path would be hundreds of levels long.
  bool too_deep() {
    if (path_.size() <= kMaxJsonDepth) return false;
    where_ = {describe_path().first, ""};
    nested_too_deep_ = true;
    return true;
  }

  // After a value has ended: an item of the top-level list goes to on_item_, then leaves the DOM
  // (a null keeps its place), so that a long list is never held whole.
  bool finished(bool ok) {
    if (ok && on_item_ && path_.size() == 2 && !path_[0].array && path_[0].key == list_key_ &&
        path_[1].array) {
      json& item = result_[list_key_].back();
      on_item_(item, path_[1].values - 1);
      item = nullptr;
    }
    return ok;
  }

  std::pair<std::string, std::string> describe_path() const {
    std::pair<std::string, std::string> where;
    for (std::size_t i = 0; i < path_.size(); ++i) {
      const Level& level = path_[i];
      if (!level.array) {
        if (!where.second.empty()) where.second += ".";
        where.second += level.key;
        continue;
      }
      // The innermost array's failing value never started; outer arrays are inside theirs.
      const std::size_t index = i + 1 == path_.size() ? level.values : level.values - 1;
      if (i == 1 && where.second == list_key_) {
        where = {item_label_ + " " + std::to_string(index + 1), ""};
      } else {
        where.second.append("[").append(std::to_string(index)).append("]");
      }
    }
    return where;
  }

  json& result_;
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::string list_key_, item_label_;
  const JsonItemReader& on_item_;
  std::vector<Level> path_;
  std::pair<std::string, std::string> where_;
  bool duplicate_ = false;
  bool nested_too_deep_ = false;
};

}  // namespace

LocatedJson parse_located_json(std::string_view text, std::string_view list_key,
                               std::string_view item_label, const JsonItemReader& on_item) {
  LocatedJson out;
  LocatingParser parser(out.document, list_key, item_label, on_item);
  try {
    if (!json::sax_parse(text.begin(), text.end(), &parser)) {
      if (parser.duplicate()) out.error = "'" + parser.field() + "' is given twice";
      if (parser.nested_too_deep()) {
        out.error = "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) +
                    " levels (the most allowed)";
      }
    }
  } catch (const json::exception& e) {
    // Error 406 is a number too large for a double (it would be ±inf): name its field. A syntax
    // error may lie after the field last read, so it gets the item and nlohmann's line/column.
    // nlohmann quotes the token it read last, however long: its message is cut short.
    const std::string what = cut_short(e.what(), 200);
    out.error = e.id == 406 ? "'" + parser.field() + "': a number out of the range of a double (" +
                                  what + "); numbers must be finite"
                            : "not valid JSON: " + what;
  }
  if (!out.error.empty()) {
    out.item = parser.where();
    out.document = json();
  }
  return out;
}

std::string json_excerpt(const json& value, std::size_t max_chars) {
  // Depth first with a stack of the open containers and the next element of each.
  struct Open {
    const json* container;
    json::const_iterator next;
  };
  std::vector<Open> open;
  std::string out;
  const json* pending = &value;
  while (out.size() <= max_chars) {
    if (pending != nullptr) {
      if (pending->is_structured()) {
        out += pending->is_array() ? '[' : '{';
        open.push_back({pending, pending->cbegin()});
      } else if (pending->is_string() &&
                 pending->get_ref<const std::string&>().size() > max_chars) {
        out += json(pending->get_ref<const std::string&>().substr(0, max_chars))
                   .dump(-1, ' ', false, json::error_handler_t::replace);
      } else {
        out += pending->dump(-1, ' ', false, json::error_handler_t::replace);
      }
      pending = nullptr;
    }
    if (open.empty()) break;
    Open& top = open.back();
    if (top.next == top.container->cend()) {
      out += top.container->is_array() ? ']' : '}';
      open.pop_back();
      continue;
    }
    if (top.next != top.container->cbegin()) out += ',';
    if (top.container->is_object()) {
      out += json(top.next.key()).dump(-1, ' ', false, json::error_handler_t::replace) + ':';
    }
    pending = &*top.next;
    ++top.next;
  }
  return cut_short(std::move(out), max_chars);
}

}  // namespace screwik
