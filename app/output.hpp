#pragma once
// Run output: particle frames in HDF5 with an XDMF index for ParaView.
#include <hdf5.h>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "fluid/particles.hpp"

namespace emps {

class FrameWriter {
public:
    // Creates dir/run.h5 and writes the resolved case as root attributes.
    FrameWriter(const std::string& dir, const toml::table& resolvedCase);
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    void write(const Particles& p, double time, long step);
    // A rows x cols array of doubles at path (groups created as needed).
    void writeArray(const std::string& path, const std::vector<double>& data, std::size_t rows, std::size_t cols);
    int frames() const { return static_cast<int>(times_.size()); }

private:
    void writeXdmf() const;
    std::string dir_;
    hid_t file_ = -1;
    std::vector<double> times_;
    std::vector<std::size_t> counts_;
};

}  // namespace emps
