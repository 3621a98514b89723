#include "sim/state.hpp"

#include "coupling/block_state.hpp"

namespace emps {

nlohmann::json stateToJson(const SimState& s) {
    nlohmann::json j = {{"rebuilds", s.rebuilds}, {"compactions", s.compactions}, {"metrics", s.metrics}};
    if (const auto& c = s.channel)
        j["channel"] = {{"shift", c->shift}, {"crest", c->crest}, {"station_depth", c->stationDepth},
                        {"added", c->added}, {"removed", c->removed}, {"followed_depth", c->followedDepth}};
    if (s.blocks) j["blocks"] = blocksToJson(*s.blocks);
    if (!s.probes.is_null()) j["probes"] = s.probes;
    return j;
}

void stateFromJson(const nlohmann::json& j, SimState& s) {
    s.rebuilds = j.at("rebuilds").get<long>();
    s.compactions = j.value("compactions", 0L);
    s.metrics = j.at("metrics");
    if (j.contains("channel")) {
        const auto& c = j.at("channel");
        s.channel = OpenChannel::State{c.at("shift"),   c.at("crest"),   c.at("station_depth"),
                                       c.at("added"),   c.at("removed"), c.value("followed_depth", 0.0)};
    }
    if (j.contains("blocks")) s.blocks = blocksFromJson(j.at("blocks"));
    if (j.contains("probes")) s.probes = j.at("probes");
}

}  // namespace emps
