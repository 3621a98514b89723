#pragma once
// The scene builders behind the registry in scene.cpp: each reads its own
// keys, makes the geometry and sets the scene's optional parts. A new scene
// kind is a builder here and one line in the registry.
#include "cases/case_file.hpp"
#include "cases/scene.hpp"

namespace emps {

void buildHydrostatic(const CaseReader& in, Scene& s);  // tank.cpp
void buildDamBreak(const CaseReader& in, Scene& s);     // tank.cpp
void buildDropJet(const CaseReader& in, Scene& s);      // drop_jet.cpp
// [[block_layers]]: the blocks an armour layer's few numbers describe (block_layers.cpp).
std::vector<BlockSpec> readBlockLayers(const CaseReader& in, const Scene& s);

}  // namespace emps
