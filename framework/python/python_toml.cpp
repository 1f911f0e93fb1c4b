#include "python_toml.hpp"

#include <sstream>
#include <string>

namespace py = pybind11;

namespace millsim::python {

namespace {

py::object node_to_python(const toml::node& node) {
  if (const auto* t = node.as_table()) return to_python(*t);
  if (const auto* a = node.as_array()) {
    py::list list;
    for (const toml::node& item : *a)
      list.append(node_to_python(item));
    return list;
  }
  if (const auto v = node.value_exact<bool>()) return py::bool_(*v);
  if (const auto v = node.value_exact<int64_t>()) return py::int_(*v);
  if (const auto v = node.value_exact<double>()) return py::float_(*v);
  if (const auto v = node.value_exact<std::string>()) return py::str(*v);
  std::ostringstream text; // dates and times
  node.visit([&](auto&& n) { text << n; });
  return py::str(text.str());
}

void append_to_array(toml::array& array, const py::handle& value, const std::string& key);

// Inserts `value` under `name` (a bool before an int: Python's bool is an int).
template <typename Insert>
void insert_value(const py::handle& value, const std::string& key, Insert&& insert) {
  if (py::isinstance<py::bool_>(value)) {
    insert(value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    insert(value.cast<int64_t>());
  } else if (py::isinstance<py::float_>(value)) {
    insert(value.cast<double>());
  } else if (py::isinstance<py::str>(value)) {
    insert(value.cast<std::string>());
  } else if (py::isinstance<py::dict>(value)) {
    insert(to_toml(value.cast<py::dict>()));
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    toml::array array;
    for (const py::handle item : value)
      append_to_array(array, item, key);
    insert(std::move(array));
  } else {
    throw py::type_error(key +
                         ": a scene value must be a bool, int, float, str, list or dict, "
                         "not " +
                         std::string(py::str(value.get_type().attr("__name__"))));
  }
}

void append_to_array(toml::array& array, const py::handle& value, const std::string& key) {
  insert_value(value, key, [&](auto&& v) { array.push_back(std::forward<decltype(v)>(v)); });
}

std::string quoted(const std::string& text) { // JSON strings are TOML basic strings
  return py::module_::import("json").attr("dumps")(text).cast<std::string>();
}

} // namespace

std::string toml_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return quoted(value.cast<std::string>());
  std::string out;
  if (py::isinstance<py::dict>(value)) {
    for (const auto& [k, v] : value.cast<py::dict>())
      out.append(out.empty() ? "{" : ", ")
          .append(quoted(py::str(k)))
          .append(" = ")
          .append(toml_text(v));
    return out.empty() ? "{}" : out.append("}");
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    for (const py::handle item : value)
      out.append(out.empty() ? "[" : ", ").append(toml_text(item));
    return out.empty() ? "[]" : out.append("]");
  }
  throw py::type_error("a scene value must be a bool, int, float, str, list or dict, not " +
                       std::string(py::str(value.get_type().attr("__name__"))));
}

py::dict to_python(const toml::table& table) {
  py::dict out;
  for (const auto& [key, node] : table)
    out[py::str(std::string(key.str()))] = node_to_python(node);
  return out;
}

toml::table to_toml(const py::dict& dict) {
  toml::table out;
  for (const auto& [key, value] : dict) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("scene keys must be str");
    const std::string name = key.cast<std::string>();
    insert_value(value, name,
                 [&](auto&& v) { out.insert_or_assign(name, std::forward<decltype(v)>(v)); });
  }
  return out;
}

} // namespace millsim::python
