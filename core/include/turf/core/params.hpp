// Parameters declared once (issue 8 item 6): each component's parameter struct has one
// ParamSchema beside it that names every field's key, unit, range, default and one line of
// documentation. The scenario loader, `--planner-param KEY=VALUE`, the planner registry and the
// `turf params` listing all read values through that schema, so a key, its unit and its range
// are written exactly once. The pattern follows OMPL's ParamSet (declared, range-checked
// parameters set by name from text) and B-Human's one parameter struct per component.
//
// Values arrive as text with an origin ("file.yaml:12:5" or "--planner-param") and are parsed
// strictly: a number must be finite and use the whole text, an integer must be integral, a flag
// is true/false, a choice is one of its names. Every refusal is a core::ConfigError whose
// message names the origin, the key path, the value and the allowed range.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "turf/core/error.hpp"

namespace turf::core {

/// Kind of a parameter's value.
enum class ParamKind : std::uint8_t { Bool, Int, Real, Choice };

/// Printable kind ("bool", "int", "real", "choice").
const char* toString(ParamKind kind);

/// One parameter as described to users (listings, README tables, error messages).
struct ParamInfo {
  std::string key;                   ///< key within its struct, e.g. "repulsion_range_m"
  ParamKind kind = ParamKind::Real;  ///< value kind
  std::string unit;                  ///< unit ("m", "s", "deg", "" for none)
  double min = 0.0;                  ///< smallest allowed value (Int, Real; in the given unit)
  double max = 0.0;                  ///< largest allowed value (Int, Real; in the given unit)
  std::vector<std::string> choices;  ///< allowed names (Choice)
  std::string default_text;          ///< default value as text, in the given unit
  std::string doc;                   ///< one line of documentation
};

/// A value given by a user, not yet checked.
struct ParamText {
  std::string key;     ///< parameter key within its struct (may be dotted for groups: "a.b")
  std::string value;   ///< the value as written
  std::string origin;  ///< where it was written ("file.yaml:12:5", "--planner-param")
  std::string path;    ///< full key path for messages ("agent.walk.step_period_s"); empty: key
};

/// Strict text-to-value parsers shared by all schemas. Each returns false when `text` is not a
/// value of the kind (the caller builds the message).
namespace parse {
/// A finite decimal or exponent number using all of `text` (leading '+' allowed).
bool real(const std::string& text, double& out);
/// An integer in [-2^63, 2^63) using all of `text` (a real with no fraction, e.g. "3.0", too).
bool integer(const std::string& text, std::int64_t& out);
/// true/false (also True/TRUE/yes/no/on/off, as YAML 1.1 readers accept).
bool flag(const std::string& text, bool& out);
}  // namespace parse

/// Number as short text (%.6g): what messages and listings print.
std::string formatNumber(double v);
/// "value V is out of range [min, max] unit" for a parameter's declared range.
std::string outOfRangeMessage(const std::string& value, const ParamInfo& info);

/// The declarations of one parameter struct S. Built once (usually in a function-local static
/// beside S) and then only read: const member functions are thread-safe.
template <class S>
class ParamSchema {
 public:
  /// Declares a real-valued field stored in the given unit, allowed in [min, max].
  ParamSchema& real(std::string key, double S::*field, std::string unit, double min, double max,
                    std::string doc) {
    return realScaled(std::move(key), field, std::move(unit), min, max, 1.0, std::move(doc));
  }
  /// Declares a field stored in radians but written in degrees, allowed in [min_deg, max_deg].
  ParamSchema& degrees(std::string key, double S::*field_rad, double min_deg, double max_deg,
                       std::string doc) {
    return realScaled(std::move(key), field_rad, "deg", min_deg, max_deg, kRadPerDeg,
                      std::move(doc));
  }
  /// Declares an integer field (int, std::uint8_t, ...) allowed in [min, max].
  template <class T>
  ParamSchema& integer(std::string key, T S::*field, std::string unit, T min, T max,
                       std::string doc) {
    Entry e;
    e.info = {std::move(key), ParamKind::Int, std::move(unit), double(min), double(max), {}, {},
              std::move(doc)};
    e.set = [field, min, max](S& s, const ParamText& t, const ParamInfo& info) {
      std::int64_t v = 0;
      if (!parse::integer(t.value, v)) fail(t, "expected an integer, found '" + t.value + "'");
      if (v < static_cast<std::int64_t>(min) || v > static_cast<std::int64_t>(max))
        failRange(t, info);
      s.*field = static_cast<T>(v);
    };
    e.get = [field](const S& s) { return std::to_string(static_cast<std::int64_t>(s.*field)); };
    e.check = [field, min, max](const S& s) { return s.*field >= min && s.*field <= max; };
    entries_.push_back(std::move(e));
    return *this;
  }
  /// Declares a boolean field.
  ParamSchema& flag(std::string key, bool S::*field, std::string doc) {
    Entry e;
    e.info = {std::move(key), ParamKind::Bool, "", 0.0, 1.0, {"true", "false"}, {}, std::move(doc)};
    e.set = [field](S& s, const ParamText& t, const ParamInfo&) {
      bool v = false;
      if (!parse::flag(t.value, v)) fail(t, "expected true or false, found '" + t.value + "'");
      s.*field = v;
    };
    e.get = [field](const S& s) { return std::string(s.*field ? "true" : "false"); };
    e.check = [](const S&) { return true; };
    entries_.push_back(std::move(e));
    return *this;
  }
  /// Declares an enum (or any equality-comparable) field chosen by name.
  template <class E>
  ParamSchema& choice(std::string key, E S::*field, std::vector<std::pair<std::string, E>> names,
                      std::string doc) {
    Entry e;
    std::vector<std::string> labels;
    for (const auto& [name, value] : names) labels.push_back(name);
    e.info = {std::move(key), ParamKind::Choice, "", 0.0, 0.0, labels, {}, std::move(doc)};
    e.set = [field, names](S& s, const ParamText& t, const ParamInfo& info) {
      for (const auto& [name, value] : names) {
        if (name == t.value) {
          s.*field = value;
          return;
        }
      }
      fail(t, "unknown value '" + t.value + "' (known: " + join(info.choices) + ")");
    };
    e.get = [field, names](const S& s) {
      for (const auto& [name, value] : names)
        if (s.*field == value) return name;
      return std::string("?");
    };
    e.check = [field, names](const S& s) {
      return std::any_of(names.begin(), names.end(),
                         [&](const auto& n) { return s.*field == n.second; });
    };
    entries_.push_back(std::move(e));
    return *this;
  }
  /// Declares every parameter of a member struct under "prefix.key" (under "key" when `prefix`
  /// is empty: the member's keys read as the outer struct's own).
  template <class Sub>
  ParamSchema& group(const std::string& prefix, Sub S::*field, const ParamSchema<Sub>& sub) {
    for (const auto& se : sub.entries()) {
      Entry e;
      e.info = se.info;
      e.info.key = prefix.empty() ? se.info.key : prefix + "." + se.info.key;
      e.set = [field, se](S& s, const ParamText& t, const ParamInfo&) {
        se.set(s.*field, t, se.info);
      };
      e.get = [field, se](const S& s) { return se.get(s.*field); };
      e.check = [field, se](const S& s) { return se.check(s.*field); };
      entries_.push_back(std::move(e));
    }
    return groupConstraints(field, sub);
  }

  /// Declares a rule across fields (e.g. "min_log_odds <= max_log_odds"), checked by check()
  /// and setAll(); `description` is the message when it fails.
  ParamSchema& constraint(std::string description, std::function<bool(const S&)> holds) {
    constraints_.push_back({std::move(description), std::move(holds)});
    return *this;
  }
  /// Rules of a member struct, checked on that member.
  template <class Sub>
  ParamSchema& groupConstraints(Sub S::*field, const ParamSchema<Sub>& sub) {
    for (const auto& c : sub.constraints())
      constraints_.push_back({c.first, [field, f = c.second](const S& s) { return f(s.*field); }});
    return *this;
  }

  /// True when `key` is declared.
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// Declared keys in declaration order.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.info.key);
    return out;
  }
  /// Sets one parameter of `target` from text. Throws ConfigError naming the origin and key for
  /// an unknown key (listing the known ones), a malformed value or one out of range; `target`
  /// is unchanged then.
  void set(S& target, const ParamText& given) const {
    const Entry* e = find(given.key);
    if (e == nullptr) fail(given, "unknown parameter (known: " + join(keys()) + ")");
    e->set(target, given, e->info);
  }
  /// Sets several parameters in order (all-or-nothing: on error `target` is unchanged).
  void setAll(S& target, const std::vector<ParamText>& given) const {
    S copy = target;
    for (const ParamText& t : given) set(copy, t);
    if (!given.empty()) checkConstraints(copy, given.front().origin);
    target = copy;
  }
  /// Throws ConfigError (prefixed by `origin`) for the first field of `value` out of its range:
  /// for values composed in code rather than read. The message names the key as
  /// "<section>.<key>" when `section` is given.
  void check(const S& value, const std::string& origin, const std::string& section = "") const {
    for (const auto& e : entries_) {
      if (!e.check(value)) {
        ParamText t{e.info.key, e.get(value), origin,
                    section.empty() ? std::string() : section + "." + e.info.key};
        failRange(t, e.info);
      }
    }
    checkConstraints(value, origin);
  }
  /// Throws ConfigError (prefixed by `origin`) for the first cross-field rule `value` breaks.
  void checkConstraints(const S& value, const std::string& origin) const {
    for (const auto& [description, holds] : constraints_)
      if (!holds(value)) throw ConfigError(configMessage(origin, "", description));
  }
  /// Descriptions with the defaults taken from `defaults`.
  std::vector<ParamInfo> describe(const S& defaults = S{}) const {
    std::vector<ParamInfo> out;
    for (const auto& e : entries_) {
      ParamInfo i = e.info;
      i.default_text = e.get(defaults);
      out.push_back(std::move(i));
    }
    return out;
  }
  /// Current value of `key` in `value` as text (in the declared unit); empty if unknown.
  std::string get(const S& value, const std::string& key) const {
    const Entry* e = find(key);
    return e ? e->get(value) : std::string();
  }

  /// One declared parameter: description plus typed access (used by group()).
  struct Entry {
    ParamInfo info;  ///< description (default_text left empty)
    std::function<void(S&, const ParamText&, const ParamInfo&)> set;  ///< parse + check + store
    std::function<std::string(const S&)> get;                         ///< value as text
    std::function<bool(const S&)> check;                              ///< within range
  };
  /// The declarations.
  const std::vector<Entry>& entries() const { return entries_; }
  /// The cross-field rules (description, predicate).
  const std::vector<std::pair<std::string, std::function<bool(const S&)>>>& constraints() const {
    return constraints_;
  }

 private:
  static constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

  ParamSchema& realScaled(std::string key, double S::*field, std::string unit, double min,
                          double max, double scale, std::string doc) {
    Entry e;
    e.info = {std::move(key), ParamKind::Real, std::move(unit), min, max, {}, {}, std::move(doc)};
    e.set = [field, min, max, scale](S& s, const ParamText& t, const ParamInfo& info) {
      double v = 0.0;
      if (!parse::real(t.value, v)) fail(t, "expected a finite number, found '" + t.value + "'");
      if (!(v >= min && v <= max)) failRange(t, info);
      s.*field = v * scale;
    };
    e.get = [field, scale](const S& s) { return formatNumber(s.*field / scale); };
    e.check = [field, min, max, scale](const S& s) {
      const double v = s.*field / scale;
      // a tolerance for values converted to radians and back
      const double tol = 1e-9 * std::max(1.0, std::max(std::abs(min), std::abs(max)));
      return v >= min - tol && v <= max + tol;
    };
    entries_.push_back(std::move(e));
    return *this;
  }
  const Entry* find(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.info.key == key) return &e;
    return nullptr;
  }
  [[noreturn]] static void fail(const ParamText& t, const std::string& message) {
    throw ConfigError(configMessage(t.origin, t.path.empty() ? t.key : t.path, message));
  }
  [[noreturn]] static void failRange(const ParamText& t, const ParamInfo& info) {
    fail(t, outOfRangeMessage(t.value, info));
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) {
      if (!out.empty()) out += ", ";
      out += s;
    }
    return out.empty() ? "none" : out;
  }

  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, std::function<bool(const S&)>>> constraints_;
};

}  // namespace turf::core
