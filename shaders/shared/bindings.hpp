#pragma once
// C++ side of shaders/shared/bindings.h.
#include "shaders/shared/gpu_types.hpp"

#include "shaders/shared/bindings.h"

// The transparent surfaces' own bindings follow the scene draw's material textures.
static_assert(TRANSPARENT_BINDING_FIRST_EXTRA == SCENE_BINDING_TEXTURES + MATERIAL_SLOT_COUNT);
// Every node's own bindings lie below the lighting environment's.
static_assert(SCENE_BINDING_TEXTURES + MATERIAL_SLOT_COUNT <= LIGHTING_ENV_FIRST_BINDING);
static_assert(LIST_INSERT_BINDING_OCCUPIED < LIGHTING_ENV_FIRST_BINDING);
static_assert(INFERRED_MATERIAL_BINDING_COUNTERS < LIGHTING_ENV_FIRST_BINDING);
static_assert(OPAQUE_LIGHTING_BINDING_EMISSIVE < LIGHTING_ENV_FIRST_BINDING);
static_assert(INFERRED_LIGHTING_BINDING_DEPTH < LIGHTING_ENV_FIRST_BINDING);
