#include "app/output.hpp"

#include "app/h5.hpp"
#include "app/version.hpp"

#include <filesystem>
#include <numeric>
#include <fmt/format.h>
#include <fmt/os.h>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace emps {

namespace {
using h5::attrDoubles;
using h5::attrString;
using h5::check;

// Each leaf of the case becomes a root attribute named by its dotted path.
void caseAttributes(hid_t file, const toml::node& node, const std::string& path) {
    if (const auto* t = node.as_table()) {
        for (const auto& [k, v] : *t) caseAttributes(file, v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()));
    } else if (const auto* a = node.as_array()) {
        std::vector<double> nums;
        bool numeric = true;
        for (std::size_t i = 0; i < a->size(); ++i) {
            const auto& e = *a->get(i);
            if (e.is_table() || e.is_array())
                caseAttributes(file, e, fmt::format("{}.{}", path, i));
            else if (auto v = e.value<double>())
                nums.push_back(*v);
            else
                numeric = false;
        }
        if (numeric && !nums.empty()) attrDoubles(file, path, nums);
    } else if (auto v = node.value<double>(); v && !node.is_boolean()) {
        attrDoubles(file, path, {*v});
    } else if (node.is_boolean()) {
        attrString(file, path, *node.value<bool>() ? "true" : "false");
    } else if (auto s = node.value<std::string>()) {
        attrString(file, path, *s);
    }
}
}  // namespace

namespace {
// ParaView's view of a 2D frame: a vector field as (x, 0, z), as DualSPHysics
// writes it, so that z is up in the 3D view and Glyph finds a 3-component
// vector. In single precision: they are for viewing (12 bytes a particle
// each); the N x 2 doubles stay for analysis and scripts (README).
constexpr bool kSpatialCopies = kDim == 2;
[[maybe_unused]] void writeSpatial(hid_t group, const std::string& name, const std::vector<Vec>& v, const char* units) {
    std::vector<float> xyz(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        xyz[3 * i] = static_cast<float>(v[i][0]);
        xyz[3 * i + 1] = 0.0f;
        xyz[3 * i + 2] = static_cast<float>(v[i][kUp]);
    }
    h5::write(group, name.c_str(), H5T_NATIVE_FLOAT, xyz.data(), v.size(), 3);
    if (*units) h5::attrOnDataset(group, name.c_str(), "units", units);
}
}  // namespace

namespace {
hid_t createRunFile(const std::string& dir) {
    std::filesystem::create_directories(dir);
    return H5Fcreate((dir + "/run.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
}
}  // namespace

FrameWriter::FrameWriter(const std::string& dir, const toml::table& resolvedCase,
                         const std::vector<std::pair<std::string, std::string>>& provenance)
    : dir_(dir), file_(createRunFile(dir), H5Fclose, "creating " + dir + "/run.h5") {
    caseAttributes(file_, resolvedCase, "");
    std::ostringstream text;
    text << resolvedCase;
    attrString(file_, "case_toml", text.str());
    for (const auto& [name, value] : provenance) attrString(file_, name, value);
    h5::group(file_, "frames");
}

namespace {
std::vector<std::string> linkNames(hid_t group) {
    std::vector<std::string> names;
    H5Literate(group, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr,
               [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
                   static_cast<std::vector<std::string>*>(out)->emplace_back(name);
                   return 0;
               },
               &names);
    return names;
}
}  // namespace

FrameWriter::FrameWriter(const std::string& dir, const FrameLog& log)
    : dir_(dir),
      file_(H5Fopen((dir + "/run.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose,
            "reopening " + dir + "/run.h5 to continue it"),
      log_(log) {
    for (const auto& name : linkNames(file_))
        if (name != "frames") check(H5Ldelete(file_, name.c_str(), H5P_DEFAULT), "delete");
    const h5::Handle g(H5Gopen2(file_, "frames", H5P_DEFAULT), H5Gclose, "opening /frames");
    for (const auto& name : linkNames(g))
        if (std::stoul(name) >= log_.times.size()) check(H5Ldelete(g, name.c_str(), H5P_DEFAULT), "delete");
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
    writeXdmf();
}

FrameWriter::~FrameWriter() = default;

void FrameWriter::write(const Particles& p, double time, long step) {
    const std::string name = fmt::format("frames/{:06d}", frames());
    const h5::Handle g(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "creating group " + name);
    const hsize_t n = p.size();
    forEachField(p, [&](FieldInfo info, const auto& field) {
        if (!info.inFrames) return;
        h5::writeField(g, info.name, field);
        if (*info.units) h5::attrOnDataset(g, info.name, "units", info.units);
        if constexpr (kSpatialCopies && std::is_same_v<typename std::decay_t<decltype(field)>::value_type, Vec>)
            writeSpatial(g, std::string(info.name) + "_xyz", field, info.units);
    });
    // The frame's cells for ParaView: one vertex per particle. Without this
    // connectivity VTK's Xdmf3 reader makes points and no cells, which its
    // default views do not draw.
    std::vector<std::int32_t> index(n);
    std::iota(index.begin(), index.end(), 0);
    h5::writeField(g, "index", index);
    attrDoubles(g, "time", {time});
    attrDoubles(g, "step", {static_cast<double>(step)});
    // Flushed at every frame so that a crash later loses nothing written.
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
    log_.times.push_back(time);
    log_.counts.push_back(n);
    writeXdmf();
}

void FrameWriter::writeArray(const NamedArray& a) {
    h5::write(file_, a.path.c_str(), H5T_NATIVE_DOUBLE, a.data.data(), a.rows, a.cols, true);
    if (!a.columns.empty()) h5::attrOnDataset(file_, a.path.c_str(), "columns", a.columns);
    if (!a.units.empty()) h5::attrOnDataset(file_, a.path.c_str(), "units", a.units);
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
}

namespace {
// XDMF's name for a field's element type.
template <class T>
std::string xdmfNumberType() {
    if constexpr (std::is_same_v<T, Kind> || std::is_same_v<T, std::uint8_t>) return "NumberType=\"UChar\" Precision=\"1\"";
    else if constexpr (std::is_integral_v<T>) return fmt::format("NumberType=\"Int\" Precision=\"{}\"", sizeof(T));
    else return "NumberType=\"Float\" Precision=\"8\"";
}
}  // namespace

void FrameWriter::writeXdmf() const {
    const Particles none;  // the field list's element types, for the attributes' types
    // Written to a temporary and renamed: a reader never sees half a file.
    const std::string tmp = dir_ + "/run.xmf.tmp";
    {
        auto out = fmt::output_file(tmp);
        out.print("<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n");
        out.print("<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
        for (std::size_t f = 0; f < log_.times.size(); ++f) {
            const auto n = log_.counts[f];
            const std::string g = fmt::format("run.h5:/frames/{:06d}", f);
            out.print("<Grid Name=\"frame{}\" GridType=\"Uniform\">\n<Time Value=\"{:.9g}\"/>\n", f, log_.times[f]);
            out.print("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{0}\" NodesPerElement=\"1\">\n<DataItem "
                      "Dimensions=\"{0}\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">{1}/index</DataItem>\n</Topology>\n",
                      n, g);
            out.print("<Geometry GeometryType=\"XYZ\">\n<DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"{}\" "
                      "Format=\"HDF\">{}/{}</DataItem>\n</Geometry>\n",
                      n, kSpatialCopies ? 4 : 8, g, kSpatialCopies ? "position_xyz" : "position");
            forEachField(none, [&](FieldInfo info, const auto& field) {
                using T = typename std::decay_t<decltype(field)>::value_type;
                if (!info.inFrames || std::string_view(info.name) == "position") return;
                const bool vector = h5::valuesPer<T>() > 1;
                const std::string dims = vector ? fmt::format("{} 3", n) : fmt::format("{}", n);
                const bool copy = vector && kSpatialCopies;
                const std::string set = std::string(info.name) + (copy ? "_xyz" : "");
                // The particles' ids as VTK's global ids: they follow a particle from frame to frame.
                const char* type = vector ? "Vector" : std::string_view(info.name) == "id" ? "GlobalId" : "Scalar";
                out.print("<Attribute Name=\"{0}\" AttributeType=\"{1}\" Center=\"Node\">\n<DataItem Dimensions=\"{2}\" "
                          "{3} Format=\"HDF\">{4}/{5}</DataItem>\n</Attribute>\n",
                          info.name, type, dims, copy ? "NumberType=\"Float\" Precision=\"4\"" : xdmfNumberType<T>(), g, set);
            });
            out.print("</Grid>\n");
        }
        out.print("</Grid>\n");
        writeXdmfViews(out);
        out.print("</Domain>\n</Xdmf>\n");
    }
    std::filesystem::rename(tmp, dir_ + "/run.xmf");
}

}  // namespace emps
