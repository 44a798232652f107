// Data out of a run (the thesis's TextOutput): `--export csv|ply` writes each frame's
// particles (position, velocity, mass, charge, lifetime, blocked) to one file a frame,
// <scene>_<frame>.csv or .ply beside the video, as the frame is drawn (nothing is held).
// CSV is for pandas and matplotlib; binary little-endian PLY for Blender, ParaView, MeshLab.
#pragma once

#include <filesystem>
#include <string>

#include "sim/particle_system.h"

namespace opensim::demos {

enum class ExportFormat { None, Csv, Ply };

// "", "csv" or "ply"; throws ParamError naming the option and the accepted values.
ExportFormat parseExportFormat(const std::string& text);

// Writes the particles as they are at `frame`, atomically; returns the file written.
std::filesystem::path exportFrame(ExportFormat format, const std::filesystem::path& folder,
                                  const std::string& scene, int frame,
                                  const sim::ParticleSystem& particles);

}  // namespace opensim::demos
