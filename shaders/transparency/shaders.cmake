# The transparency techniques' shaders and variants, included by shaders/CMakeLists.txt
# (paths are relative to shaders/). A new technique lists its shaders here, next
# to its GLSL files, and nowhere else.
# Transparency: one geometry shader per technique and lighting mode
# (_plain, _atmosphere, _atmosphere_fast: passes/transparency/transparent_geometry.hpp),
# and the resolves.
skyglass_shader_variant(NAME transparent_forward_plain.frag SOURCE transparency/transparent_forward.frag)
skyglass_shader_variant(NAME transparent_forward_atmosphere.frag SOURCE transparency/transparent_forward.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE)
skyglass_shader_variant(NAME transparent_forward_atmosphere_fast.frag SOURCE transparency/transparent_forward.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE ATMOSPHERE_FAST_SKY)
skyglass_shader_variant(NAME transparent_wboit_accumulate_plain.frag
                        SOURCE transparency/transparent_wboit_accumulate.frag)
skyglass_shader_variant(NAME transparent_wboit_accumulate_atmosphere.frag
                        SOURCE transparency/transparent_wboit_accumulate.frag DEFINES TRANSPARENCY_ATMOSPHERE)
skyglass_shader_variant(NAME transparent_wboit_accumulate_atmosphere_fast.frag
                        SOURCE transparency/transparent_wboit_accumulate.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE ATMOSPHERE_FAST_SKY)
skyglass_shader(transparency/transparent_wboit_composite.frag)
skyglass_shader_variant(NAME transparent_list_insert_plain.frag SOURCE transparency/transparent_list_insert.frag)
skyglass_shader_variant(NAME transparent_list_insert_atmosphere.frag SOURCE transparency/transparent_list_insert.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE)
skyglass_shader_variant(NAME transparent_list_insert_atmosphere_fast.frag
                        SOURCE transparency/transparent_list_insert.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE ATMOSPHERE_FAST_SKY)
# The linked-list resolve sorts K = LIST_DEPTH entries per walk (TransparencySettings::list_depth).
skyglass_shader_variant(NAME transparent_list_resolve_k8.comp SOURCE transparency/transparent_list_resolve.comp
                        DEFINES LIST_DEPTH=8)
skyglass_shader_variant(NAME transparent_list_resolve_k16.comp SOURCE transparency/transparent_list_resolve.comp
                        DEFINES LIST_DEPTH=16)
skyglass_shader_variant(NAME transparent_list_resolve_k32.comp SOURCE transparency/transparent_list_resolve.comp
                        DEFINES LIST_DEPTH=32)
# The reference technique inserts into the same lists with 32-byte fp32 nodes.
skyglass_shader_variant(NAME transparent_reference_insert_plain.frag SOURCE transparency/transparent_list_insert.frag
                        DEFINES LIST_NODES_FP32)
skyglass_shader_variant(NAME transparent_reference_insert_atmosphere.frag
                        SOURCE transparency/transparent_list_insert.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE LIST_NODES_FP32)
skyglass_shader_variant(NAME transparent_reference_insert_atmosphere_fast.frag
                        SOURCE transparency/transparent_list_insert.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE ATMOSPHERE_FAST_SKY LIST_NODES_FP32)
skyglass_shader(transparency/transparent_reference_resolve.comp)

# Inferred lighting: stippled G-buffer, lighting, DSF material pass. On the
# fast sky path the G-buffer and material passes bind the froxels but do not fog:
# the lighting pass applies aerial perspective with the full tables.
skyglass_shader(transparency/inferred_depth.frag)
skyglass_shader_variant(NAME inferred_gbuffer_plain.frag SOURCE transparency/inferred_gbuffer.frag)
skyglass_shader_variant(NAME inferred_gbuffer_atmosphere.frag SOURCE transparency/inferred_gbuffer.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE)
skyglass_shader_variant(NAME inferred_lighting_plain.frag SOURCE transparency/inferred_lighting.frag)
skyglass_shader_variant(NAME inferred_lighting_atmosphere.frag SOURCE transparency/inferred_lighting.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE)
skyglass_shader_variant(NAME inferred_material_plain.frag SOURCE transparency/inferred_material.frag)
skyglass_shader_variant(NAME inferred_material_atmosphere.frag SOURCE transparency/inferred_material.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE)
skyglass_shader_variant(NAME inferred_gbuffer_atmosphere_fast.frag SOURCE transparency/inferred_gbuffer.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE ATMOSPHERE_FAST_SKY)
skyglass_shader_variant(NAME inferred_material_atmosphere_fast.frag SOURCE transparency/inferred_material.frag
                        DEFINES TRANSPARENCY_ATMOSPHERE ATMOSPHERE_FAST_SKY)
