# The importers: OBJ (its own reader), glTF accessors, textures, refusals,
# data URIs, file references, mutated files and lights, mostly read through scene files.
vkphong_add_unit_test(import_tests
  SOURCES obj_test.cpp obj_import_test.cpp obj_reader_test.cpp obj_corpus_test.cpp gltf_accessor_test.cpp
          gltf_refusal_test.cpp gltf_texture_test.cpp texture_test.cpp data_uri_test.cpp
          file_reference_test.cpp gltf_mutation_test.cpp gltf_lights_test.cpp gltf_scene_test.cpp
          gltf_animation_test.cpp gltf_material_maps_test.cpp gltf_points_lines_test.cpp gltf_corpus_messages_test.cpp
  LIBS vkphong_scenefile vkphong_import_internals vkphong_io nlohmann_json::nlohmann_json)
