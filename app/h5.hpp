#pragma once
// Thin helpers over the HDF5 C API shared by the run output and the checkpoints.
#include <hdf5.h>
#include <string>
#include <vector>

namespace emps::h5 {

void check(herr_t status, const char* what);
// A rows x cols dataset (1-D when cols == 1) at name below loc.
void write(hid_t loc, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols);
// Reads a whole dataset into out, which is resized to hold it; T must match type.
template <class T>
void read(hid_t loc, const char* name, hid_t type, std::vector<T>& out, std::size_t valuesPerElement = 1);
void attrDoubles(hid_t obj, const std::string& name, const std::vector<double>& v);
void attrString(hid_t obj, const std::string& name, const std::string& value);

}  // namespace emps::h5
