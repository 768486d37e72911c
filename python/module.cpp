// _quicksand: the drivers of src/app (qs_app) for Python; python/quicksand/__init__.py is the
// public face (quicksand.run, quicksand.Result, quicksand.schemes, quicksand.version).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "app/drivers.hpp"
#include "core/error.hpp"
#include "scene/reader.hpp"

namespace py = pybind11;

namespace {

const char* const kDictSource = "<dict>";  // the scene's name in messages and result.json's "scene"

[[noreturn]] void bad_value(const std::string& key, const py::handle& v, const std::string& why) {
  const std::string type = py::str(py::type::of(v).attr("__name__"));
  throw qs::InputError(fmt::format("{}: {}: {} ({})", kDictSource, key.empty() ? "<top>" : key, why, type));
}

toml::table to_table(const py::dict& d, const std::string& prefix);
toml::array to_array(const py::handle& l, const std::string& key);

// A Python value as a TOML value, handed to put: bool, int, float, str (and os.PathLike),
// list/tuple, dict. Numpy scalars and arrays go through their Python equivalents. (Two
// instantiations, to_table's and to_array's: the recursion goes through those two functions.)
template <class Put>
void convert(const py::handle& v, const std::string& key, const Put& put) {
  if (py::isinstance<py::bool_>(v)) {
    put(v.cast<bool>());
  } else if (py::isinstance<py::int_>(v)) {
    try {
      put(v.cast<std::int64_t>());
    } catch (const py::cast_error&) {
      bad_value(key, v, "integer out of the 64-bit range");
    }
  } else if (py::isinstance<py::float_>(v)) {
    put(v.cast<double>());
  } else if (py::isinstance<py::str>(v)) {
    put(v.cast<std::string>());
  } else if (py::isinstance<py::dict>(v)) {
    put(to_table(v.cast<py::dict>(), key));
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    put(to_array(v, key));
  } else if (py::hasattr(v, "__fspath__")) {
    put(py::module_::import("os").attr("fspath")(v).cast<std::string>());
  } else if (py::hasattr(v, "tolist")) {  // numpy scalar or array
    convert(v.attr("tolist")(), key, put);
  } else if (v.is_none()) {
    bad_value(key, v, "None has no TOML value: leave the key out");
  } else {
    bad_value(key, v, "expected a bool, int, float, str, list or dict");
  }
}

toml::table to_table(const py::dict& d, const std::string& prefix) {
  toml::table t;
  for (const auto& [k, v] : d) {
    if (!py::isinstance<py::str>(k)) bad_value(prefix, k, "table keys must be strings");
    const std::string name = k.cast<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    convert(v, key, [&](auto&& x) { t.insert_or_assign(name, std::forward<decltype(x)>(x)); });
  }
  return t;
}

toml::array to_array(const py::handle& l, const std::string& key) {
  toml::array a;
  std::size_t n = 0;
  for (const auto& e : l) convert(e, fmt::format("{}[{}]", key, n++), [&](auto&& x) { a.push_back(std::forward<decltype(x)>(x)); });
  return a;
}

// result.json's content as Python objects (objects keep their order).
py::object to_python(const qs::io::Json& j) {
  using T = qs::io::Json::value_t;
  switch (j.type()) {
    case T::boolean: return py::bool_(j.get<bool>());
    case T::number_integer: return py::int_(j.get<std::int64_t>());
    case T::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case T::number_float: return py::float_(j.get<double>());
    case T::string: return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case T::object: {
      py::dict d;
      for (const auto& [k, e] : j.items()) d[py::str(k)] = to_python(e);
      return d;
    }
    default: return py::none();  // null (binary and discarded do not occur)
  }
}

// A table as {column: 1-D float64 array}.
py::dict to_python(const qs::app::Table& t) {
  py::dict d;
  const auto n = static_cast<py::ssize_t>(t.rows.size());
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    py::array_t<double> a(n);
    auto w = a.mutable_unchecked<1>();
    for (py::ssize_t r = 0; r < n; ++r) w(r) = t.rows[std::size_t(r)].at(c);
    d[py::str(t.columns[c])] = std::move(a);
  }
  return d;
}

// scene: a path (str) or a dict; sets: "key=value" as the command line's --set; out: the output
// folder. Returns (result dict, {table name: {column: array}}).
py::tuple run(const py::object& scene, const std::vector<std::string>& sets, const std::string& out, bool quiet,
               bool overwrite, const std::string& command) {
  qs::app::RunOptions opt;
  opt.out_dir = out;
  opt.quiet = quiet;
  opt.overwrite = overwrite;
  opt.command = command;
  opt.sets = sets;
  auto reader = [&] {
    if (py::isinstance<py::dict>(scene)) {
      opt.scene_path = kDictSource;
      return qs::scene::Reader::from_table(to_table(scene.cast<py::dict>(), ""), kDictSource,
                                           std::filesystem::current_path());
    }
    const std::string path = scene.cast<std::string>();
    opt.scene_path = std::filesystem::absolute(path).lexically_normal().string();
    return qs::scene::Reader::from_file(path);
  }();
  for (const auto& s : sets) reader.apply_override(s);
  qs::app::RunOutput r;
  {
    py::gil_scoped_release release;
    try {
      r = qs::app::run_scene(reader, opt);
    } catch (...) {
      std::fflush(stdout);
      throw;
    }
    std::fflush(stdout);  // the progress lines before whatever Python prints next
  }
  py::dict tables;
  for (const auto& t : r.tables) tables[py::str(t.name)] = to_python(t);
  return py::make_tuple(to_python(r.result), tables);
}

py::list schemes() {
  // The same card as `quicksand schemes --json` (app::scheme_card): one definition of its fields.
  py::list l;
  for (const auto& i : qs::app::all_schemes()) l.append(to_python(qs::app::scheme_card(i)));
  return l;
}

}  // namespace

PYBIND11_MODULE(_quicksand, m) {
  m.doc() = "quicksand's drivers (src/app); use the quicksand package, not this module";
  py::register_exception<qs::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<qs::DivergenceError>(m, "DivergenceError", PyExc_RuntimeError);
  m.def("run", &run, py::arg("scene"), py::arg("sets"), py::arg("out"), py::arg("quiet"), py::arg("overwrite"),
        py::arg("command"), "Run a scene (a path or a dict) into the folder out; returns (result, tables).");
  m.def("keys", &qs::app::keys, py::arg("kind"), py::arg("markdown"), "`quicksand keys`' text.");
  m.def("template", &qs::app::scene_template, py::arg("kind"), "`quicksand template KIND`'s scene.");
  m.def("schemes", &schemes, "The registered collision operators, solid and pressure boundaries.");
  m.def("version", &qs::app::version, "quicksand's version.");
  m.def("commit", &qs::app::commit, "The commit it was built from (git describe).");
  m.def("build_info", &qs::app::build_info, "What `quicksand --version` prints after the program's name.");
}
