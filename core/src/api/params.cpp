#include "irl/params.h"

#include <stdexcept>

#include <fmt/format.h>

namespace irl {

static std::string number_text(double v) { return fmt::format("{}", v); }

std::string to_text(const Value& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return number_text(d); }
    std::string operator()(const std::string& s) const { return s; }
  };
  return std::visit(Visitor{}, v);
}

std::string ParamSpec::expected() const {
  switch (type) {
    case ParamType::boolean:
      return "true or false";
    case ParamType::text:
      return "text";
    case ParamType::choice: {
      return fmt::format("one of: {}", fmt::join(choices, ", "));
    }
    case ParamType::integer:
    case ParamType::real:
      break;
  }
  const std::string what = type == ParamType::integer ? "integer" : "real";
  if (min && max) {
    return fmt::format("{} in {}{}, {}{}", what, min_open ? "(" : "[", number_text(*min),
                       number_text(*max), max_open ? ")" : "]");
  }
  if (min) return fmt::format("{} {} {}", what, min_open ? ">" : ">=", number_text(*min));
  if (max) return fmt::format("{} {} {}", what, max_open ? "<" : "<=", number_text(*max));
  return what;
}

std::string ParamSpec::default_text() const {
  return default_value ? to_text(*default_value) : "required";
}

ParamSpec boolean(std::string name, bool def, std::string doc) {
  return ParamSpec{std::move(name), ParamType::boolean, Value{def}, {}, {}, false, false, {},
                   std::move(doc)};
}

ParamSpec integer(std::string name, std::int64_t def, std::string doc) {
  return ParamSpec{std::move(name), ParamType::integer, Value{def}, {}, {}, false, false, {},
                   std::move(doc)};
}

ParamSpec real(std::string name, double def, std::string doc) {
  return ParamSpec{std::move(name), ParamType::real, Value{def}, {}, {}, false, false, {},
                   std::move(doc)};
}

ParamSpec text(std::string name, std::string def, std::string doc) {
  return ParamSpec{
      std::move(name), ParamType::text, Value{std::move(def)}, {}, {}, false, false, {},
      std::move(doc)};
}

ParamSpec choice(std::string name, std::vector<std::string> choices, std::string def,
                 std::string doc) {
  return ParamSpec{std::move(name), ParamType::choice,  Value{std::move(def)}, {}, {}, false,
                   false,           std::move(choices), std::move(doc)};
}

const Value& Params::at(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("parameter '" + key + "' was not declared");
  return it->second;
}

template <class T>
static const T& get_as(const Value& v, const std::string& key) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("parameter '" + key + "' read with the wrong type");
}

bool Params::get_bool(const std::string& key) const { return get_as<bool>(at(key), key); }
std::int64_t Params::get_int(const std::string& key) const {
  return get_as<std::int64_t>(at(key), key);
}
double Params::get_real(const std::string& key) const { return get_as<double>(at(key), key); }
const std::string& Params::get_text(const std::string& key) const {
  return get_as<std::string>(at(key), key);
}

}  // namespace irl
