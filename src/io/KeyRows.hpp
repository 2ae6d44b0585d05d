#pragma once
// The key table's row builders, shared by the files that hold its rows (io/KeyTable.cpp,
// io/KeyTableObjects.cpp): each returns a Key (io/Keys.hpp) of one type with its unit, range,
// default and one-line doc; the modifiers below (required, applies, derived, within, of)
// change one thing about it.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "io/Keys.hpp"

namespace moorfarm::io::keys::row {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline Key number(std::string name, std::string unit, Range range, double fallback, std::string default_text, std::string doc) {
  Key k;
  k.name = std::move(name), k.type = Type::Number, k.unit = std::move(unit), k.range = range;
  k.fallback = fallback, k.default_text = std::move(default_text), k.doc = std::move(doc);
  return k;
}

inline Key integer(std::string name, std::string unit, long lo, long hi, long fallback, std::string doc) {
  Key k = number(std::move(name), std::move(unit), Range{double(lo), double(hi), false, false, ""}, double(fallback),
                 std::to_string(fallback), std::move(doc));
  k.type = Type::Integer;
  return k;
}

inline Key boolean(std::string name, bool fallback, std::string doc) {
  Key k;
  k.name = std::move(name), k.type = Type::Boolean, k.fallback = fallback ? 1.0 : 0.0;
  k.default_text = fallback ? "true" : "false", k.doc = std::move(doc);
  return k;
}

inline Key choice(std::string name, std::vector<std::string> choices, int fallback, std::string doc) {
  Key k;
  k.name = std::move(name), k.type = Type::Choice, k.choices = std::move(choices), k.fallback = fallback;
  k.default_text = k.choices.at(fallback), k.doc = std::move(doc);
  return k;
}

inline Key required(Key k) {
  k.required = true;
  k.fallback = std::numeric_limits<double>::quiet_NaN();
  k.default_text = "required";
  return k;
}

inline Key orTable(Key k) {
  k.type = Type::NumberOrTable;
  return k;
}

/// A key whose value is not a number (a map, a list, a name, a vector): no fallback the table
/// keeps, its default as the reference shows it, and `allowed` where the type cannot say.
inline Key typed(std::string name, Type type, std::string unit, std::string default_text, std::string allowed, std::string doc) {
  Key k;
  k.name = std::move(name), k.type = type, k.unit = std::move(unit), k.fallback = std::numeric_limits<double>::quiet_NaN();
  k.default_text = std::move(default_text), k.allowed = std::move(allowed), k.doc = std::move(doc);
  return k;
}

/// A required name: of a type, a point, a body.
inline Key text(std::string name, std::string allowed, std::string doc) {
  return required(typed(std::move(name), Type::Text, "", "", std::move(allowed), std::move(doc)));
}

/// A required [x, y, z] of any numbers in `unit`.
inline Key vector3(std::string name, const char* unit, std::string doc) {
  Key k = required(typed(std::move(name), Type::Vector3, unit, "", "", std::move(doc)));
  k.range = any(unit);
  return k;
}

/// The key belongs to these kinds of its section's type only (", "-separated).
inline Key applies(Key k, std::string kinds) {
  k.applies = std::move(kinds);
  return k;
}

/// A default the reader derives (from other keys): none the table keeps, shown as `text`.
inline Key derived(Key k, std::string text) {
  k.fallback = std::numeric_limits<double>::quiet_NaN();
  k.default_text = std::move(text);
  return k;
}

/// A vector key's bound on each of its numbers.
inline Key within(Key k, Range r) {
  k.range = r;
  return k;
}

/// A number key read into `member` of its section's struct T (keys::readBound).
template <class T>
Key bound(Key k, double T::*member) {
  k.member = [member](void* into) -> double& { return static_cast<T*>(into)->*member; };
  k.owner = std::type_index(typeid(T));
  k.initial = [member] { return T{}.*member; };
  return k;
}

/// A map that may instead be the word `none` (it then removes an extended template's).
inline Key orNone(Key k) {
  k.or_none = true;
  return k;
}

/// A map, list or map of objects whose keys are section `path`'s.
inline Key of(Key k, std::string path) {
  k.of = std::move(path);
  return k;
}

/// The rows of the farm's objects (io/KeyTableObjects.cpp): lines, points, rods, bodies,
/// templates, shared lines, failures, layout; appended to `t`.
void objectSections(std::vector<Section>& t);

}  // namespace moorfarm::io::keys::row
