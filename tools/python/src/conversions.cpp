#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "bindings.hpp"
#include "cecbs/core/number_text.hpp"
#include "cecbs/highlevel/settings_registry.hpp"

namespace cecbs::python {

namespace {

std::string shortest(double v) {
  std::string text = shortest_number(v, NonFinite::Yaml);
  // "5" would read back as an integer; a float setting stays a float.
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

// A string as a double-quoted YAML scalar: it reads back as that string, never
// as a number or a boolean.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The items of a one-line flow list "[a, b, c]" (the settings write no nesting).
std::vector<std::string> flow_items(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  for (std::size_t k = 1; k + 1 < text.size(); ++k) {
    if (text[k] == ',') {
      items.push_back(item);
      item.clear();
    } else if (text[k] != ' ') {
      item += text[k];
    }
  }
  if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace

py::object yaml_value(const std::string& text) {
  if (text == "true") return py::bool_(true);
  if (text == "false") return py::bool_(false);
  if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
    py::list out;
    for (const std::string& item : flow_items(text)) out.append(yaml_value(item));
    return out;
  }
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"')
    return py::str(text.substr(1, text.size() - 2));
  const std::size_t digits = text.find_first_not_of("0123456789", text.front() == '-' ? 1 : 0);
  if (!text.empty() && digits == std::string::npos && text != "-") return py::int_(py::str(text));
  if (text == ".inf" || text == "+.inf") return py::float_(std::numeric_limits<double>::infinity());
  if (text == "-.inf") return py::float_(-std::numeric_limits<double>::infinity());
  if (text == ".nan") return py::float_(std::numeric_limits<double>::quiet_NaN());
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (!text.empty() && ec == std::errc() && end == text.data() + text.size()) return py::float_(v);
  return py::str(text);
}

py::object setting_value(const std::string& key, const std::string& text) {
  const SettingInfo* info = find_setting(key);
  if (!info || text == "auto") return yaml_value(text);
  switch (info->type) {
    case SettingType::Number:
    case SettingType::NumberOrAuto: {
      const py::object v = yaml_value(text);
      return py::isinstance<py::int_>(v) ? py::float_(v) : v;
    }
    case SettingType::NumbersOrAuto: {
      py::list out;
      for (const std::string& item : flow_items(text)) {
        const py::object v = yaml_value(item);
        out.append(py::isinstance<py::int_>(v) ? py::float_(v) : v);
      }
      return out;
    }
    case SettingType::Choice:
      return py::str(text);
    default:
      return yaml_value(text);
  }
}

std::string yaml_text(const py::handle& value, const std::string& field) {
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, py::module_::import("numpy").attr("bool_")))
    return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return quoted(value.cast<std::string>());
  // Integers (Python's and numpy's) have __index__; floats do not.
  if (PyIndex_Check(value.ptr())) return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__")) {
    if (!py::isinstance<py::sequence>(value)) return shortest(value.cast<double>());
  }
  if (py::isinstance<py::sequence>(value) || py::isinstance<py::array>(value)) {
    std::string out = "[";
    std::size_t k = 0;
    for (const py::handle item : value) {
      out += (k ? ", " : "") + yaml_text(item, field + "[" + std::to_string(k) + "]");
      ++k;
    }
    return out + "]";
  }
  throw std::invalid_argument(field + ": expected a number, a string, a boolean or a list, got " +
                              py::repr(value).cast<std::string>());
}

Vec2 to_point(const py::handle& value, const std::string& field) {
  const auto fail = [&] {
    return std::invalid_argument(field + ": expected a point [x, y] of two numbers, got " +
                                 py::repr(value).cast<std::string>());
  };
  if (py::isinstance<py::str>(value) || !py::hasattr(value, "__len__") || py::len(value) != 2) throw fail();
  try {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    return {seq[0].cast<double>(), seq[1].cast<double>()};
  } catch (const py::cast_error&) {
    throw fail();
  } catch (const py::error_already_set&) {
    throw fail();
  }
}

py::array_t<double> points_array(const std::vector<Vec2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    a(i, 0) = points[i].x();
    a(i, 1) = points[i].y();
  }
  return out;
}

void require_existing_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::path(path), ec) || ec) return;
  errno = ENOENT;
  PyErr_SetFromErrnoWithFilename(PyExc_FileNotFoundError, path.c_str());
  throw py::error_already_set();
}

}  // namespace cecbs::python
