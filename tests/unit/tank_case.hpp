#pragma once
// A small still-tank case that the case-file and command-line tests edit.
inline constexpr const char* kTank = R"(name = "t"
scene = "hydrostatic"
gravity = [0.0, -9.81]
[particles]
spacing = 0.02
influence_ratio = 2.1
[time]
dt = 2.0e-4
end = 0.1
output_interval = 0.05
[fluid]
density = 1000.0
viscosity = 1.0e-6
sound_speed = 15.0
[tank]
width = 0.2
height = 0.2
[water]
depth = 0.1
)";
