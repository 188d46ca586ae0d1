// The `granet._granet` extension: packings from arrays or files, and the command line's
// commands as functions returning their `--json` object (as text; the package turns it into
// dicts and numpy arrays). The Python API itself is python/granet/__init__.py.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <functional>
#include <map>

#include "compress_command.hpp"
#include "floppy_command.hpp"
#include "granet/core/error.hpp"
#include "granet/version.hpp"
#include "info_command.hpp"
#include "modes_command.hpp"
#include "moduli_command.hpp"
#include "packing_arrays.hpp"
#include "packing_options.hpp"
#include "prepare_command.hpp"
#include "progress_line.hpp"
#include "relax_command.hpp"
#include "root_result.hpp"
#include "runtime.hpp"

namespace py = pybind11;
using namespace granet;

namespace {

/// A packing held for Python: as read (or built), with the name reports give it.
struct PythonPacking {
  ReadResult read;
  std::string name;
};

/// Progress of long commands to a Python callable while the command runs (GIL released).
class ProgressToPython {
public:
  explicit ProgressToPython(py::object callback) : callback_(std::move(callback)) {
    if (callback_.is_none()) return;
    apps::progress_sink().emit = [this](const std::string& text) {
      py::gil_scoped_acquire gil;
      callback_(text);
    };
  }
  ~ProgressToPython() { apps::progress_sink().emit = nullptr; }
  ProgressToPython(const ProgressToPython&) = delete;
  ProgressToPython& operator=(const ProgressToPython&) = delete;

private:
  py::object callback_;
};

using PackingCommand = nlohmann::json (*)(const std::vector<std::string>&, const ReadResult*);

const std::map<std::string, PackingCommand>& packing_commands() {
  static const std::map<std::string, PackingCommand> commands = {
      {"info", apps::info_json},     {"moduli", apps::moduli_json}, {"modes", apps::modes_json},
      {"floppy", apps::floppy_json}, {"relax", apps::relax_json},   {"compress", apps::compress_json}};
  return commands;
}

/// `granet COMMAND ARGS --json` on every rank (collectively); rank 0's JSON text.
std::string run(const std::string& command, const std::vector<std::string>& args, const PythonPacking* packing,
                py::object progress) {
  const ReadResult* in_memory = packing ? &packing->read : nullptr;
  std::function<nlohmann::json()> call;
  if (command == "prepare") {
    call = [&] { return apps::prepare_json(args); };
  } else {
    const auto found = packing_commands().find(command);
    if (found == packing_commands().end()) throw py::value_error("granet has no command '" + command + "'");
    call = [&args, in_memory, f = found->second] { return f(args, in_memory); };
  }
  ProgressToPython sink(std::move(progress));
  py::gil_scoped_release release;
  return apps::result_from_root(call).dump();
}

PythonPacking read_file(const std::filesystem::path& path, const std::string& format, long frame, long state, std::optional<double> E,
                   std::optional<double> nu, std::optional<double> mu, std::optional<double> density) {
  apps::PackingOptions options;
  options.path = path.string();
  options.format = format;
  options.frame = frame;
  options.state = state;
  options.material = {E, nu, mu, density};
  return {options.read(), options.path};
}

template <class Rows>
py::array_t<double> rows_of_three(const Rows& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int d = 0; d < 3; ++d) view(k, d) = rows[k](d);
  return out;
}

}  // namespace

PYBIND11_MODULE(_granet, m) {
  m.doc() = "granet: elastic moduli of granular contact networks (C++ extension; use the `granet` package)";
  python::start_runtime();
  m.def("_finalize", &python::stop_runtime, "Finalise Kokkos, then MPI if granet initialised it (atexit)");
  m.attr("__version__") = version_string;
  m.def("mpi_rank", &python::world_rank, "This process's rank in MPI_COMM_WORLD");
  m.def("mpi_size", &python::world_size, "The number of ranks of MPI_COMM_WORLD");

  // granet's errors keep granet's messages; bad input is a ValueError.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<NumericalError>(m, "NumericalError", PyExc_ArithmeticError);
  py::register_exception<IoError>(m, "IoError", PyExc_OSError);
  py::register_exception<InternalError>(m, "InternalError", PyExc_RuntimeError);

  py::class_<PythonPacking>(m, "Packing")
      .def(py::init([](python::Doubles positions, python::Doubles diameters, python::Doubles cell,
                       std::optional<python::Doubles> origin, std::optional<python::Integers> ids,
                       std::optional<python::Doubles> velocities, std::optional<python::Doubles> angular_velocities,
                       std::optional<python::Integers> contacts, std::optional<python::Doubles> tangential_forces,
                       std::optional<python::Doubles> normal_forces, std::optional<python::Integers> images, double E,
                       double nu, double mu, double density, const std::string& name) {
             python::PackingArrays arrays{positions,  diameters,         cell,          origin,        ids,   velocities,
                                          angular_velocities, contacts, tangential_forces, normal_forces, images, {}};
             arrays.material = {E, nu, mu, density};
             return PythonPacking{python::packing_from_arrays(arrays, name), name};
           }),
           py::arg("positions"), py::arg("diameters"), py::arg("cell"), py::kw_only(), py::arg("origin") = py::none(),
           py::arg("ids") = py::none(), py::arg("velocities") = py::none(), py::arg("angular_velocities") = py::none(),
           py::arg("contacts") = py::none(), py::arg("tangential_forces") = py::none(),
           py::arg("normal_forces") = py::none(), py::arg("images") = py::none(), py::arg("E") = Material{}.youngs_modulus,
           py::arg("nu") = Material{}.poisson_ratio, py::arg("mu") = Material{}.friction,
           py::arg("density") = Material{}.density, py::arg("name") = "<arrays>")
      .def_property_readonly("name", [](const PythonPacking& p) { return p.name; })
      .def_property_readonly("format", [](const PythonPacking& p) {
        return p.read.format == PackingFormat::automatic ? std::string("memory") : format_name(p.read.format);
      })
      .def_property_readonly("notes", [](const PythonPacking& p) { return p.read.notes; })
      .def_property_readonly("n_grains", [](const PythonPacking& p) { return p.read.packing.n_grains(); })
      .def("__len__", [](const PythonPacking& p) { return p.read.packing.n_grains(); })
      .def_property_readonly("positions", [](const PythonPacking& p) { return rows_of_three(p.read.packing.position); })
      .def_property_readonly("velocities", [](const PythonPacking& p) { return rows_of_three(p.read.packing.velocity); })
      .def_property_readonly("diameters", [](const PythonPacking& p) { return py::array_t<double>(py::cast(p.read.packing.diameter)); })
      .def_property_readonly("ids", [](const PythonPacking& p) { return py::array_t<std::int64_t>(py::cast(p.read.packing.id)); })
      .def_property_readonly("cell", [](const PythonPacking& p) {
        const Eigen::Matrix3d h = p.read.packing.cell.h();
        std::vector<Eigen::Vector3d> rows = {h.col(0), h.col(1), h.col(2)};  // one cell vector per row
        return rows_of_three(rows);
      })
      .def_property_readonly("origin", [](const PythonPacking& p) {
        const Eigen::Vector3d o = p.read.packing.cell.origin();
        return py::array_t<double>(py::cast(std::vector<double>{o[0], o[1], o[2]}));
      })
      .def_property_readonly("material", [](const PythonPacking& p) {
        const Material& m = p.read.packing.material;
        py::dict d;
        d["E"] = m.youngs_modulus, d["nu"] = m.poisson_ratio, d["mu"] = m.friction, d["density"] = m.density;
        return d;
      })
      .def_property_readonly("contacts", [](const PythonPacking& p) {
        py::array_t<std::int64_t> out({static_cast<py::ssize_t>(p.read.packing.contacts.size()), py::ssize_t{2}});
        auto view = out.mutable_unchecked<2>();
        for (std::size_t c = 0; c < p.read.packing.contacts.size(); ++c)
          view(c, 0) = static_cast<std::int64_t>(p.read.packing.contacts[c].i),
          view(c, 1) = static_cast<std::int64_t>(p.read.packing.contacts[c].j);
        return out;
      })
      .def_property_readonly("tangential_forces", [](const PythonPacking& p) {
        std::vector<Eigen::Vector3d> forces;
        for (const StoredContact& c : p.read.packing.contacts) forces.push_back(c.tangential_force);
        return rows_of_three(forces);
      })
      .def("save", [](const PythonPacking& p, const std::filesystem::path& path) { write_granet_hdf5(path.string(), p.read.packing); },
           py::arg("path"), "Write the packing (with its contacts) as a granet HDF5 file")
      .def("__repr__", [](const PythonPacking& p) {
        return "<granet.Packing '" + p.name + "': " + std::to_string(p.read.packing.n_grains()) + " grains, " +
               std::to_string(p.read.packing.contacts.size()) + " stored contacts>";
      });

  m.def("read", &read_file, py::arg("path"), py::arg("format") = "auto", py::arg("frame") = -1, py::arg("state") = -1,
        py::arg("E") = py::none(), py::arg("nu") = py::none(), py::arg("mu") = py::none(),
        py::arg("density") = py::none(),
        "Read a packing file as `granet info` does (granet HDF5, LAMMPS dump, plain text)");
  m.def("_run", &run, py::arg("command"), py::arg("args"), py::arg("packing") = nullptr, py::arg("progress") = py::none(),
        "`granet COMMAND ARGS --json` on every rank; rank 0's JSON text");
}
