#include "app/h5.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <stdexcept>


namespace emps::h5 {

void check(herr_t status, const char* what) {
    if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
}

void write(hid_t loc, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols) {
    const hsize_t dims[2] = {rows, cols};
    const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
    const hid_t set = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(fmt::format("HDF5: cannot create dataset {}", name));
    if (rows > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
    H5Dclose(set);
    H5Sclose(space);
}

template <class T>
void read(hid_t loc, const char* name, hid_t type, std::vector<T>& out, std::size_t valuesPerElement) {
    const hid_t set = H5Dopen2(loc, name, H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(fmt::format("HDF5: no dataset {}", name));
    const hid_t space = H5Dget_space(set);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    out.resize(static_cast<std::size_t>(n) / valuesPerElement);
    if (n > 0) check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), name);
    H5Sclose(space);
    H5Dclose(set);
}
template void read(hid_t, const char*, hid_t, std::vector<double>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<Vec>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<std::uint8_t>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<std::int32_t>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<std::int64_t>&, std::size_t);
template void read(hid_t, const char*, hid_t, std::vector<Kind>&, std::size_t);

void attrDoubles(hid_t obj, const std::string& name, const std::vector<double>& v) {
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

void attrOnDataset(hid_t loc, const char* dataset, const std::string& name, const std::string& value) {
    const hid_t set = H5Dopen2(loc, dataset, H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(std::string("HDF5: cannot open ") + dataset);
    attrString(set, name, value);
    H5Dclose(set);
}

}  // namespace emps::h5
