#include "app/checkpoint.hpp"

#include <filesystem>
#include <hdf5.h>
#include <stdexcept>

#include "app/h5.hpp"
#include "cases/case_file.hpp"

namespace emps {

std::string checkpointPath(const std::string& dir) { return dir + "/checkpoint.h5"; }

namespace {
nlohmann::json toJson(const rigid::State& s) {
    return {s.center.x(), s.center.y(), s.angle, s.velocity.x(), s.velocity.y(), s.angularVelocity};
}
}  // namespace

nlohmann::json blocksToJson(const BlockCoupling::State& s) {
    nlohmann::json bodies = nlohmann::json::array(), force = nlohmann::json::array(), history = nlohmann::json::array();
    for (const auto& b : s.bodies) bodies.push_back(toJson(b));
    for (const auto& f : s.force) force.push_back({f[0], f[kUp]});
    for (const auto& h : s.history) {
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& r : h)
            rows.push_back({r.t, r.center[0], r.center[kUp], r.angle, r.velocity[0], r.velocity[kUp], r.angularVelocity,
                            r.force[0], r.force[kUp], r.torque, r.contact});
        history.push_back(rows);
    }
    return {{"bodies", bodies}, {"force", force}, {"torque", s.torque}, {"history", history}};
}

BlockCoupling::State blocksFromJson(const nlohmann::json& j) {
    BlockCoupling::State s;
    for (const auto& b : j.at("bodies"))
        s.bodies.push_back({rigid::Vec2(b[0], b[1]), b[2].get<double>(), rigid::Vec2(b[3], b[4]), b[5].get<double>()});
    for (const auto& f : j.at("force")) s.force.push_back(planar(f[0], f[1]));
    j.at("torque").get_to(s.torque);
    for (const auto& h : j.at("history")) {
        s.history.emplace_back();
        for (const auto& r : h)
            s.history.back().push_back({r[0], planar(r[1], r[2]), r[3].get<double>(), planar(r[4], r[5]), r[6].get<double>(),
                                        planar(r[7], r[8]), r[9].get<double>(), r[10].get<bool>()});
    }
    return s;
}

void writeCheckpoint(const std::string& dir, const Checkpoint& c) {
    std::filesystem::create_directories(dir);
    const std::string path = checkpointPath(dir), tmp = path + ".tmp";
    const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0) throw std::runtime_error("cannot create " + tmp);
    const auto& p = c.particles;
    const hsize_t n = p.size();
    h5::write(f, "position", H5T_NATIVE_DOUBLE, p.pos.data(), n, kDim);
    h5::write(f, "velocity", H5T_NATIVE_DOUBLE, p.vel.data(), n, kDim);
    h5::write(f, "pressure", H5T_NATIVE_DOUBLE, p.pressure.data(), n, 1);
    h5::write(f, "number_density", H5T_NATIVE_DOUBLE, p.numberDensity.data(), n, 1);
    h5::write(f, "kind", H5T_NATIVE_UINT8, p.kind.data(), n, 1);
    h5::write(f, "id", H5T_NATIVE_INT64, p.id.data(), n, 1);
    h5::write(f, "body", H5T_NATIVE_INT32, p.body.data(), n, 1);
    if (c.searchPositions.size() == n)
        h5::write(f, "search_position", H5T_NATIVE_DOUBLE, c.searchPositions.data(), n, kDim);
    if (c.searchNeeds.size() == n) h5::write(f, "search_needs", H5T_NATIVE_UINT8, c.searchNeeds.data(), n, 1);
    h5::attrDoubles(f, "time", {c.time});
    nlohmann::json head = c.state;
    head["steps"] = c.steps;
    head["next_id"] = p.nextId;
    // CBOR keeps every double exactly, infinities and NaN included.
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(head);
    h5::write(f, "state_cbor", H5T_NATIVE_UINT8, bytes.data(), bytes.size(), 1);
    h5::check(H5Fclose(f), "close");
    std::filesystem::rename(tmp, path);
}

Checkpoint readCheckpoint(const std::string& dir) {
    const std::string path = checkpointPath(dir);
    if (!std::filesystem::exists(path))
        throw CaseError("--resume: no checkpoint in " + dir + " (expected " + path + ")");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw CaseError("--resume: cannot open " + path);
    Checkpoint c;
    try {
        auto& p = c.particles;
        std::vector<std::uint8_t> kinds, bytes;
        h5::read(f, "position", H5T_NATIVE_DOUBLE, p.pos, kDim);
        h5::read(f, "velocity", H5T_NATIVE_DOUBLE, p.vel, kDim);
        h5::read(f, "pressure", H5T_NATIVE_DOUBLE, p.pressure);
        h5::read(f, "number_density", H5T_NATIVE_DOUBLE, p.numberDensity);
        h5::read(f, "kind", H5T_NATIVE_UINT8, kinds);
        h5::read(f, "id", H5T_NATIVE_INT64, p.id);
        h5::read(f, "body", H5T_NATIVE_INT32, p.body);
        h5::read(f, "state_cbor", H5T_NATIVE_UINT8, bytes);
        if (H5Lexists(f, "search_position", H5P_DEFAULT) > 0)
            h5::read(f, "search_position", H5T_NATIVE_DOUBLE, c.searchPositions, kDim);
        if (H5Lexists(f, "search_needs", H5P_DEFAULT) > 0)
            h5::read(f, "search_needs", H5T_NATIVE_UINT8, c.searchNeeds);
        p.kind.resize(kinds.size());
        for (std::size_t i = 0; i < kinds.size(); ++i) p.kind[i] = static_cast<Kind>(kinds[i]);
        c.state = nlohmann::json::from_cbor(bytes);
        c.steps = c.state.at("steps").get<long>();
        p.nextId = c.state.at("next_id").get<std::int64_t>();
        std::vector<double> t(1);
        const hid_t a = H5Aopen(f, "time", H5P_DEFAULT);
        h5::check(H5Aread(a, H5T_NATIVE_DOUBLE, t.data()), "time");
        H5Aclose(a);
        c.time = t[0];
    } catch (const std::exception& e) {
        H5Fclose(f);
        throw CaseError("--resume: " + path + " is unreadable: " + e.what());
    }
    H5Fclose(f);
    return c;
}

}  // namespace emps
