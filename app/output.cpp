#include "app/output.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fmt/os.h>
#include <sstream>
#include <stdexcept>

namespace emps {

namespace {
void check(herr_t status, const char* what) {
    if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
}

template <class T>
void writeDataset(hid_t group, const char* name, hid_t type, const T* data, hsize_t rows, hsize_t cols) {
    const hsize_t dims[2] = {rows, cols};
    const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
    const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(fmt::format("HDF5: cannot create dataset {}", name));
    if (rows > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
    H5Dclose(set);
    H5Sclose(space);
}

void attrDouble(hid_t obj, const std::string& name, const std::vector<double>& v) {
    const hsize_t n = v.size();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    check(H5Awrite(a, H5T_NATIVE_DOUBLE, v.data()), "attribute");
    H5Aclose(a);
    H5Sclose(space);
}

void attrString(hid_t obj, const std::string& name, const std::string& value) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::max<std::size_t>(1, value.size()));
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    check(H5Awrite(a, type, value.data()), "attribute");
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
}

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
        if (numeric && !nums.empty()) attrDouble(file, path, nums);
    } else if (auto v = node.value<double>(); v && !node.is_boolean()) {
        attrDouble(file, path, {*v});
    } else if (node.is_boolean()) {
        attrString(file, path, *node.value<bool>() ? "true" : "false");
    } else if (auto s = node.value<std::string>()) {
        attrString(file, path, *s);
    }
}
}  // namespace

FrameWriter::FrameWriter(const std::string& dir, const toml::table& resolvedCase) : dir_(dir) {
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/run.h5";
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error("cannot create " + path);
    caseAttributes(file_, resolvedCase, "");
    std::ostringstream text;
    text << resolvedCase;
    attrString(file_, "case_toml", text.str());
    const hid_t g = H5Gcreate2(file_, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g);
}

FrameWriter::~FrameWriter() {
    if (file_ >= 0) H5Fclose(file_);
}

void FrameWriter::write(const Particles& p, double time, long step) {
    const std::string name = fmt::format("frames/{:06d}", frames());
    const hid_t g = H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) throw std::runtime_error("HDF5: cannot create group " + name);
    const hsize_t n = p.size();
    writeDataset(g, "position", H5T_NATIVE_DOUBLE, p.pos.data()->data(), n, kDim);
    writeDataset(g, "velocity", H5T_NATIVE_DOUBLE, p.vel.data()->data(), n, kDim);
    writeDataset(g, "pressure", H5T_NATIVE_DOUBLE, p.pressure.data(), n, 1);
    writeDataset(g, "number_density", H5T_NATIVE_DOUBLE, p.numberDensity.data(), n, 1);
    static_assert(sizeof(Kind) == 1);
    writeDataset(g, "kind", H5T_NATIVE_UINT8, reinterpret_cast<const std::uint8_t*>(p.kind.data()), n, 1);
    writeDataset(g, "id", H5T_NATIVE_INT64, p.id.data(), n, 1);
    attrDouble(g, "time", {time});
    attrDouble(g, "step", {static_cast<double>(step)});
    H5Gclose(g);
    // Flushed at every frame so that a crash later loses nothing written.
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
    times_.push_back(time);
    counts_.push_back(n);
    writeXdmf();
}

void FrameWriter::writeArray(const std::string& path, const std::vector<double>& data, std::size_t rows, std::size_t cols) {
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    const hsize_t dims[2] = {rows, cols};
    const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
    const hid_t set = H5Dcreate2(file_, path.c_str(), H5T_NATIVE_DOUBLE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (set < 0) throw std::runtime_error("HDF5: cannot create " + path);
    check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path.c_str());
    H5Dclose(set);
    H5Sclose(space);
    H5Pclose(lcpl);
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
}

void FrameWriter::writeXdmf() const {
    // Written to a temporary and renamed: a reader never sees half a file.
    const std::string tmp = dir_ + "/run.xmf.tmp";
    {
        auto out = fmt::output_file(tmp);
        out.print("<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n");
        out.print("<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
        for (std::size_t f = 0; f < times_.size(); ++f) {
            const auto n = counts_[f];
            const std::string g = fmt::format("run.h5:/frames/{:06d}", f);
            out.print("<Grid Name=\"frame{}\" GridType=\"Uniform\">\n<Time Value=\"{:.9g}\"/>\n", f, times_[f]);
            out.print("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n", n);
            out.print("<Geometry GeometryType=\"{}\">\n<DataItem Dimensions=\"{} {}\" NumberType=\"Float\" Precision=\"8\" "
                      "Format=\"HDF\">{}/position</DataItem>\n</Geometry>\n",
                      kDim == 2 ? "XY" : "XYZ", n, kDim, g);
            out.print("<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n<DataItem Dimensions=\"{} {}\" "
                      "NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}/velocity</DataItem>\n</Attribute>\n",
                      n, kDim, g);
            for (const char* s : {"pressure", "number_density"})
                out.print("<Attribute Name=\"{0}\" AttributeType=\"Scalar\" Center=\"Node\">\n<DataItem Dimensions=\"{1}\" "
                          "NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{2}/{0}</DataItem>\n</Attribute>\n",
                          s, n, g);
            out.print("<Attribute Name=\"kind\" AttributeType=\"Scalar\" Center=\"Node\">\n<DataItem Dimensions=\"{}\" "
                      "NumberType=\"UChar\" Precision=\"1\" Format=\"HDF\">{}/kind</DataItem>\n</Attribute>\n",
                      n, g);
            out.print("</Grid>\n");
        }
        out.print("</Grid>\n</Domain>\n</Xdmf>\n");
    }
    std::filesystem::rename(tmp, dir_ + "/run.xmf");
}

}  // namespace emps
