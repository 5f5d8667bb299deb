#pragma once
// C++ side of shaders/shared/bindings.h.
#include "shaders/shared/gpu_types.hpp"

#include "shaders/shared/bindings.h"

// The transparent surfaces' own bindings follow the scene draw's material textures.
static_assert(TRANSPARENT_BINDING_LIGHTING == SCENE_BINDING_TEXTURES + MATERIAL_SLOT_COUNT);
