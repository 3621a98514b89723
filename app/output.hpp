#pragma once
// Run output: particle frames in HDF5 with an XDMF index for ParaView.
#include <hdf5.h>
#include <array>
#include <string>
#include <utility>
#include <vector>
#include <fmt/os.h>
#include <toml++/toml.h>

#include "app/h5.hpp"
#include "diagnostics/metrics.hpp"
#include "fluid/particles.hpp"

namespace emps {

// The frames written so far: what a checkpoint must know to continue run.h5.
struct FrameLog {
    std::vector<double> times;
    std::vector<std::size_t> counts;  // particles per frame
};

class FrameWriter {
public:
    // Creates dir/run.h5 and writes the resolved case and the run's
    // provenance (name, value) as root attributes.
    FrameWriter(const std::string& dir, const toml::table& resolvedCase,
                const std::vector<std::pair<std::string, std::string>>& provenance);
    // Reopens dir/run.h5 to continue after `log`: frames written after it (the
    // run went on past its last checkpoint) and the end-of-run arrays go.
    FrameWriter(const std::string& dir, const FrameLog& log);
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    void write(const Particles& p, double time, long step);
    // A rows x cols array of doubles at path (groups created as needed).
    // A result array (the blocks' series, the mean flow), with its column names and units as attributes.
    void writeArray(const NamedArray& a);
    // After the arrays: the mean flow and the blocks (sizes in the order of
    // their series) as grids ParaView draws, added to run.xmf.
    void writeViews(const std::vector<NamedArray>& arrays, const std::vector<Vec>& blockSizes);
    int frames() const { return static_cast<int>(log_.times.size()); }
    const FrameLog& log() const { return log_; }

private:
    void writeXdmf() const;
    void writeXdmfViews(fmt::ostream& out) const;
    void writeMeanFlowView(const NamedArray& u, const NamedArray& w, const std::vector<double>& originCell);
    void writeBlockViews(const std::vector<const NamedArray*>& series, const std::vector<Vec>& blockSizes);
    std::string dir_;
    h5::Handle file_;
    FrameLog log_;
    std::array<std::size_t, 2> meanFlow_ = {0, 0};  // rows (z) and columns (x) of the mean-flow grid, once written
    std::vector<double> blockTimes_;                 // the blocks' sample times, once written
    std::size_t blockCount_ = 0;
};

}  // namespace emps
