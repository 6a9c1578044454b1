lightlab_embed(lightlab_shaders lighting_common.glsl lighting.vert lighting.frag lines.vert lines.frag relight.vert relight.frag
               error_map.vert error_map.frag)
