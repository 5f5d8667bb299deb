# Every shader of the engine, compiled to SPIR-V and embedded (cmake/SkyglassShaders.cmake).
skyglass_compile_shaders(skyglass_shaders
  fullscreen.vert
  gbuffer.vert
  gbuffer.frag
  deferred_lighting.frag
  tonemap.frag
)
