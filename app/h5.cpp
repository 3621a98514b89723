#include "app/h5.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <stdexcept>


namespace emps::h5 {

void check(herr_t status, const char* what) {
    if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
}

Handle::Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
}

void Handle::close(const char* what) {
    const hid_t id = id_;
    id_ = -1;
    check(close_(id), what);
}

void write(hid_t loc, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols, bool intermediateGroups) {
    const hsize_t dims[2] = {rows, cols};
    const Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link properties");
    if (intermediateGroups) check(H5Pset_create_intermediate_group(links, 1), "intermediate groups");
    const Handle space(H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr), H5Sclose, fmt::format("dataspace of {}", name));
    const Handle set(H5Dcreate2(loc, name, type, space, links, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                     fmt::format("creating dataset {}", name));
    if (rows > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

void group(hid_t loc, const std::string& path) {
    Handle(H5Gcreate2(loc, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "creating group " + path);
}

template <class T>
void read(hid_t loc, const char* name, hid_t type, std::vector<T>& out, std::size_t valuesPerElement) {
    const Handle set(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose, fmt::format("opening dataset {}", name));
    const Handle space(H5Dget_space(set), H5Sclose, fmt::format("dataspace of {}", name));
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    out.resize(static_cast<std::size_t>(n) / valuesPerElement);
    if (n > 0) check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), name);
}
template void read(hid_t, const char*, hid_t, std::vector<double>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<Vec>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<std::uint8_t>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<std::int32_t>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<std::int64_t>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<Kind>&, std::size_t);

void attrDoubles(hid_t obj, const std::string& name, const std::vector<double>& v) {
    const hsize_t n = v.size();
    const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "attribute dataspace");
    const Handle a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                   "creating attribute " + name);
    check(H5Awrite(a, H5T_NATIVE_DOUBLE, v.data()), "attribute");
}

void attrString(hid_t obj, const std::string& name, const std::string& value) {
    const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type, std::max<std::size_t>(1, value.size())), "string size");
    const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "attribute dataspace");
    const Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "creating attribute " + name);
    check(H5Awrite(a, type, value.data()), "attribute");
}

void attrOnDataset(hid_t loc, const char* dataset, const std::string& name, const std::string& value) {
    const Handle set(H5Dopen2(loc, dataset, H5P_DEFAULT), H5Dclose, std::string("opening ") + dataset);
    attrString(set, name, value);
}

}  // namespace emps::h5
