# The lesson presets (editor/presets.hpp) are embedded beside the texture, so the editor finds them anywhere.
lightlab_embed(lightlab_assets pyramid_texture.png
  presets/seed_demo.json presets/ambient_only.json presets/diffuse_only.json presets/grazing_light.json
  presets/normal_matrix.json presets/gouraud_vs_phong.json presets/face_vs_vertex.json
  presets/squashed_sphere.gltf)
