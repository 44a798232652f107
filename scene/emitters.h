// [emitters.NAME]: the keys of an emitter (sim/emitter.h) and how one is read. An emitter is
// also a particle set of that name (its pool, numbered after the [sets]), drawn by its style
// with a colour and size that change over each particle's life.
#pragma once

#include <cstdint>

#include "scene/reader.h"
#include "sim/emitter.h"

namespace opensim::scene {

const Keys& emitterKeys();
// The emitter's simulation part; `stream` separates emitters of one seed.
sim::EmitterSpec readEmitter(Reader& r, std::uint64_t stream);

}  // namespace opensim::scene
