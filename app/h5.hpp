#pragma once
// Thin helpers over the HDF5 C API shared by the run output and the checkpoints.
#include <cstdint>
#include <hdf5.h>
#include <string>
#include <type_traits>
#include <vector>

#include "fluid/particles.hpp"

namespace emps::h5 {

// The HDF5 type of a particle field's element, and its values per element.
template <class T>
hid_t typeOf() {
    if constexpr (std::is_same_v<T, Vec> || std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
    else if constexpr (std::is_same_v<T, Kind> || std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
    else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
    else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
    else static_assert(sizeof(T) == 0, "no HDF5 type for this field");
}
template <class T>
constexpr hsize_t valuesPer() {
    if constexpr (std::is_same_v<T, Vec>) return kDim;
    else return 1;
}
static_assert(sizeof(Kind) == 1, "kind is stored as uint8");

void check(herr_t status, const char* what);

// An HDF5 identifier that closes itself, also when an error throws between
// its opening and its end: a failed write leaks no handle and leaves no file open.
class Handle {
public:
    // Throws naming `what` when id is invalid (HDF5 returns a negative id on failure).
    Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what);
    ~Handle() {
        if (id_ >= 0) close_(id_);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    operator hid_t() const { return id_; }
    // Closes now and reports a failure (a file's close is its last write).
    void close(const char* what);

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

// A rows x cols dataset (1-D when cols == 1) at name below loc; with
// intermediateGroups the groups on its path are created as needed.
void write(hid_t loc, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols,
           bool intermediateGroups = false);
// A new group at path below loc.
void group(hid_t loc, const std::string& path);
// Reads a whole dataset into out, which is resized to hold it; T must match type.
template <class T>
void read(hid_t loc, const char* name, hid_t type, std::vector<T>& out, std::size_t valuesPerElement = 1);
// A particle field (or any vector of those element types) as a dataset, and back.
template <class T>
void writeField(hid_t loc, const char* name, const std::vector<T>& v) {
    write(loc, name, typeOf<T>(), v.data(), v.size(), valuesPer<T>());
}
template <class T>
void readField(hid_t loc, const char* name, std::vector<T>& v) {
    read(loc, name, typeOf<T>(), v, valuesPer<T>());
}
void attrDoubles(hid_t obj, const std::string& name, const std::vector<double>& v);
void attrString(hid_t obj, const std::string& name, const std::string& value);
// A string attribute on the dataset `dataset` below loc.
void attrOnDataset(hid_t loc, const char* dataset, const std::string& name, const std::string& value);

}  // namespace emps::h5
