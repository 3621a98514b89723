#include "app/checkpoint.hpp"

#include <filesystem>
#include <hdf5.h>
#include <stdexcept>

#include "app/h5.hpp"
#include "cases/case_file.hpp"

namespace emps {

std::string checkpointPath(const std::string& dir) { return dir + "/checkpoint.h5"; }

void writeCheckpoint(const std::string& dir, const Checkpoint& c) {
    std::filesystem::create_directories(dir);
    const std::string path = checkpointPath(dir), tmp = path + ".tmp";
    h5::Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "creating " + tmp);
    const auto& s = c.sim;
    const auto& p = s.particles;
    forEachField(p, [&](FieldInfo info, const auto& field) { h5::writeField(f, info.name, field); });
    if (s.search.positions.size() == p.size()) h5::writeField(f, "search_position", s.search.positions);
    if (s.search.needs.size() == p.size()) h5::writeField(f, "search_needs", s.search.needs);
    if (s.search.reach.size() == p.size()) h5::writeField(f, "search_reach", s.search.reach);
    h5::writeField(f, "search_last_move", std::vector<double>{s.search.lastMove});
    h5::attrDoubles(f, "time", {s.time});
    nlohmann::json head = c.run;
    head.update(stateToJson(s));
    head["steps"] = s.steps;
    head["next_id"] = p.nextId;
    // CBOR keeps every double exactly, infinities and NaN included.
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(head);
    h5::writeField(f, "state_cbor", bytes);
    f.close("closing the checkpoint");
    std::filesystem::rename(tmp, path);
}

Checkpoint readCheckpoint(const std::string& dir) {
    const std::string path = checkpointPath(dir);
    if (!std::filesystem::exists(path))
        throw CaseError("--resume: no checkpoint in " + dir + " (expected " + path + ")");
    const hid_t opened = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (opened < 0) throw CaseError("--resume: cannot open " + path);
    const h5::Handle f(opened, H5Fclose, "opening " + path);
    Checkpoint c;
    try {
        auto& s = c.sim;
        auto& p = s.particles;
        forEachField(p, [&](FieldInfo info, auto& field) { h5::readField(f, info.name, field); });
        if (H5Lexists(f, "search_position", H5P_DEFAULT) > 0) h5::readField(f, "search_position", s.search.positions);
        if (H5Lexists(f, "search_needs", H5P_DEFAULT) > 0) h5::readField(f, "search_needs", s.search.needs);
        if (H5Lexists(f, "search_reach", H5P_DEFAULT) > 0) h5::readField(f, "search_reach", s.search.reach);
        if (H5Lexists(f, "search_last_move", H5P_DEFAULT) > 0) {
            std::vector<double> v;
            h5::readField(f, "search_last_move", v);
            if (v.size() == 1) s.search.lastMove = v[0];
        }
        std::vector<std::uint8_t> bytes;
        h5::readField(f, "state_cbor", bytes);
        nlohmann::json head = nlohmann::json::from_cbor(bytes);
        stateFromJson(head, s);
        s.steps = head.at("steps").get<long>();
        p.nextId = head.at("next_id").get<std::int64_t>();
        c.run = std::move(head);  // the run's keys, beside the simulation's that were read above
        std::vector<double> t(1);
        const h5::Handle a(H5Aopen(f, "time", H5P_DEFAULT), H5Aclose, "opening attribute time");
        h5::check(H5Aread(a, H5T_NATIVE_DOUBLE, t.data()), "time");
        s.time = t[0];
    } catch (const std::exception& e) {
        throw CaseError("--resume: " + path + " is unreadable: " + e.what());
    }
    return c;
}

}  // namespace emps
