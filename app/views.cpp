// The end-of-run arrays in forms ParaView draws beside the particles: the
// mean-flow grid as a structured grid of (u, 0, w) vectors, and the blocks
// as quadrilaterals (3D: hexahedra) at every sample of their series
// (README, "Output").
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numeric>

#include "app/h5.hpp"
#include "app/output.hpp"
#include "diagnostics/blocks.hpp"

namespace emps {

namespace {
void writeFloats(hid_t file, const std::string& path, const std::vector<float>& v, hsize_t cols, const char* units) {
    h5::write(file, path.c_str(), H5T_NATIVE_FLOAT, v.data(), v.size() / cols, cols);
    h5::attrOnDataset(file, path.c_str(), "units", units);
}
}  // namespace

void FrameWriter::writeViews(const std::vector<NamedArray>& arrays, const std::vector<Vec>& blockSizes) {
    std::map<std::string, const NamedArray*> byPath;
    for (const auto& a : arrays) byPath[a.path] = &a;
    if (byPath.count("mean_flow/u") && byPath.count("mean_flow/w") && byPath.count("mean_flow/origin_cell"))
        writeMeanFlowView(*byPath["mean_flow/u"], *byPath["mean_flow/w"], byPath["mean_flow/origin_cell"]->data);
    std::vector<const NamedArray*> series;
    for (std::size_t b = 0; b < blockSizes.size(); ++b) {
        auto it = byPath.find(fmt::format("blocks/{}/series", b));
        // Blocks are sampled together; a series missing or of another length has no common frames.
        if (it == byPath.end() || (b > 0 && it->second->rows != series[0]->rows)) break;
        series.push_back(it->second);
    }
    if (!series.empty() && series.size() == blockSizes.size()) writeBlockViews(series, blockSizes);
    h5::check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
    writeXdmf();
}

void FrameWriter::writeMeanFlowView(const NamedArray& u, const NamedArray& w, const std::vector<double>& oc) {
    const std::size_t nz = u.rows, nx = u.cols;
    std::vector<float> points(3 * nx * nz), velocity(3 * nx * nz), speed(nx * nz);
    // The cells' centres, x fastest (VTK's order). A dry cell has no velocity:
    // zero for the stream tracer, which NaN would stop, and NaN speed, so a
    // view can leave it blank.
    for (std::size_t r = 0; r < nz; ++r)
        for (std::size_t c = 0; c < nx; ++c) {
            const std::size_t k = r * nx + c;
            const bool wet = !std::isnan(u.data[k]) && !std::isnan(w.data[k]);
            points[3 * k] = static_cast<float>(oc[0] + (c + 0.5) * oc[2]);
            points[3 * k + 2] = static_cast<float>(oc[1] + (r + 0.5) * oc[2]);
            velocity[3 * k] = wet ? static_cast<float>(u.data[k]) : 0.0f;
            velocity[3 * k + 2] = wet ? static_cast<float>(w.data[k]) : 0.0f;
            speed[k] = wet ? static_cast<float>(std::hypot(u.data[k], w.data[k])) : NAN;
        }
    writeFloats(file_, "mean_flow/points_xyz", points, 3, "m");
    writeFloats(file_, "mean_flow/velocity_xyz", velocity, 3, "m/s");
    writeFloats(file_, "mean_flow/speed", speed, 1, "m/s");
    meanFlow_ = {nz, nx};
}

namespace {
// A block's corners in the world at a series row: 2D the rectangle's four
// (counter-clockwise, as (x, 0, z)), 3D the box's eight in VTK's hexahedron
// order; and its fluid force, as (fx, 0, fz) in 2D.
void blockCorners(const double* row, const Vec& size, float* corners, float* force) {
    if constexpr (kDim == 3) {
        const rigid::Quat q(row[4], row[5], row[6], row[7]);
        const double sx[8] = {-1, 1, 1, -1, -1, 1, 1, -1}, sy[8] = {-1, -1, 1, 1, -1, -1, 1, 1},
                     sz[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
        for (int k = 0; k < 8; ++k) {
            const rigid::Vec3 c = rigid::Vec3(row[1], row[2], row[3]) +
                                  q * rigid::Vec3(0.5 * sx[k] * size[0], 0.5 * sy[k] * size[1], 0.5 * sz[k] * size[2]);
            for (int a = 0; a < 3; ++a) corners[3 * k + a] = static_cast<float>(c[a]);
        }
        for (int a = 0; a < 3; ++a) force[a] = static_cast<float>(row[14 + a]);
    } else {
        const double c = std::cos(row[3]), s = std::sin(row[3]);  // t, x, z, angle, ..., fx, fz
        const double hx = 0.5 * size[0], hz = 0.5 * size[kUp];
        const double dx[4] = {-hx, hx, hx, -hx}, dz[4] = {-hz, -hz, hz, hz};
        for (int q = 0; q < 4; ++q) {
            corners[3 * q] = static_cast<float>(row[1] + c * dx[q] - s * dz[q]);
            corners[3 * q + 2] = static_cast<float>(row[2] + s * dx[q] + c * dz[q]);
        }
        force[0] = static_cast<float>(row[7]);
        force[2] = static_cast<float>(row[8]);
    }
}
constexpr std::size_t kCorners = kDim == 3 ? 8 : 4;
}  // namespace

void FrameWriter::writeBlockViews(const std::vector<const NamedArray*>& series, const std::vector<Vec>& blockSizes) {
    const std::size_t nb = series.size(), samples = series[0]->rows, cols = kBlockSeriesColumns;
    std::vector<std::int32_t> quads(kCorners * nb), ids(nb);
    std::iota(quads.begin(), quads.end(), 0);
    std::iota(ids.begin(), ids.end(), 0);
    h5::group(file_, "block_outlines");
    h5::group(file_, "block_outlines/corners");
    h5::group(file_, "block_outlines/force");
    h5::writeField(file_, "block_outlines/quads", quads);
    h5::writeField(file_, "block_outlines/id", ids);
    blockTimes_.clear();
    blockCount_ = nb;
    for (std::size_t k = 0; k < samples; ++k) {
        std::vector<float> corners(3 * kCorners * nb), force(3 * nb);
        for (std::size_t b = 0; b < nb; ++b)
            blockCorners(series[b]->data.data() + k * cols, blockSizes[b], &corners[3 * kCorners * b], &force[3 * b]);
        writeFloats(file_, fmt::format("block_outlines/corners/{:06d}", k), corners, 3, "m");
        writeFloats(file_, fmt::format("block_outlines/force/{:06d}", k), force, 3, kDim == 3 ? "N" : "N/m");
        blockTimes_.push_back(series[0]->data[k * cols]);
    }
}

namespace {
// An XDMF data item of run.h5's dataset `path`; `type` "Int" or "Float" (4 bytes).
std::string item(const std::string& dims, const char* type, const std::string& path) {
    return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"4\" Format=\"HDF\">run.h5:{}</DataItem>", dims,
                       type, path);
}
std::string attribute(const char* name, const char* kind, const char* centre, const std::string& data) {
    return fmt::format("<Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"{}\">\n{}\n</Attribute>\n", name, kind, centre, data);
}
}  // namespace

// The blocks (quadrilaterals, 3D hexahedra, at their sample times) and the mean-flow grid,
// once the run's end has written them.
void FrameWriter::writeXdmfViews(fmt::ostream& out) const {
    const std::size_t nb = blockCount_;
    const std::string nb3 = fmt::format("{} 3", nb);
    if (!blockTimes_.empty()) {
        out.print("<Grid Name=\"blocks\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
        for (std::size_t k = 0; k < blockTimes_.size(); ++k) {
            out.print("<Grid Name=\"blocks{}\" GridType=\"Uniform\">\n<Time Value=\"{:.9g}\"/>\n", k, blockTimes_[k]);
            out.print("<Topology TopologyType=\"{}\" NumberOfElements=\"{}\">\n{}\n</Topology>\n",
                      kDim == 3 ? "Hexahedron" : "Quadrilateral", nb,
                      item(fmt::format("{} {}", nb, kCorners), "Int", "/block_outlines/quads"));
            out.print("<Geometry GeometryType=\"XYZ\">\n{}\n</Geometry>\n",
                      item(fmt::format("{} 3", kCorners * nb), "Float", fmt::format("/block_outlines/corners/{:06d}", k)));
            out.print("{}", attribute("block", "Scalar", "Cell", item(fmt::format("{}", nb), "Int", "/block_outlines/id")));
            out.print("{}", attribute("fluid_force", "Vector", "Cell", item(nb3, "Float", fmt::format("/block_outlines/force/{:06d}", k))));
            out.print("</Grid>\n");
        }
        out.print("</Grid>\n");
    }
    // The mean flow as a temporal collection too (VTK's reader leaves out a
    // lone static grid beside temporal ones), the same grid at the first and
    // the last frame's time, so that it shows at every time.
    if (const auto [nz, nx] = meanFlow_; nz > 0 && !log_.times.empty()) {
        const std::string n = fmt::format("{}", nz * nx), n3 = fmt::format("{} 3", nz * nx);
        out.print("<Grid Name=\"mean_flow\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
        for (double t : {log_.times.front(), log_.times.back()}) {
            out.print("<Grid Name=\"mean_flow\" GridType=\"Uniform\">\n<Time Value=\"{:.9g}\"/>\n", t);
            out.print("<Topology TopologyType=\"3DSMesh\" Dimensions=\"{} 1 {}\"/>\n", nz, nx);
            out.print("<Geometry GeometryType=\"XYZ\">\n{}\n</Geometry>\n", item(n3, "Float", "/mean_flow/points_xyz"));
            out.print("{}", attribute("mean_velocity", "Vector", "Node", item(n3, "Float", "/mean_flow/velocity_xyz")));
            out.print("{}", attribute("mean_speed", "Scalar", "Node", item(n, "Float", "/mean_flow/speed")));
            out.print("</Grid>\n");
        }
        out.print("</Grid>\n");
    }
}

}  // namespace emps
