#version 330 core
// Samples the CPU image; the texture uses NEAREST filtering, so at 1:1 every output pixel is
// exactly one image pixel.
in vec2 v_uv;
out vec4 frag_color;

uniform sampler2D u_image;

void main() {
    frag_color = vec4(texture(u_image, v_uv).rgb, 1.0);
}
