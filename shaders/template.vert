// A vertex shader to start from (docs/shaders.md): copy it next to your scene and run
//     vkphong capture SCENE.json -o out.png --vert my.vert --frag my.frag
// shared.h declares what the host provides: the push constants `draw`, the uniform block
// `frame`, the `materials` buffer and the specialization constants.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

// The host's vertex attributes (read any of them; the pipeline feeds those you read).
layout(location = LOCATION_POSITION) in vec3 inPosition;
layout(location = LOCATION_NORMAL) in vec3 inNormal;
layout(location = LOCATION_TEXCOORD) in vec2 inTexcoord;
layout(location = LOCATION_COLOR) in vec4 inColor;  // RGBA, white where the model has none

// What template.frag reads, at the locations phong.vert uses for the same values.
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) flat out GpuMaterial material;  // a struct of 4 vec4: locations 2-5
layout(location = 7) out vec2 texcoord;
layout(location = 9) out vec4 vertexColor;  // interpolated across the face

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = draw.normalMatrix * inNormal;  // inverse transpose, from the host
    material = materials[draw.material];
    texcoord = inTexcoord;
    vertexColor = inColor;
    gl_Position = frame.projection * frame.view * world;
}
