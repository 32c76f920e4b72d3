#version 330 core
// The CPU image as it is: the texture uses NEAREST filtering, so at 1:1 every output pixel is
// exactly one image pixel. The selection, when there is one, is drawn afterwards by
// selection.frag over its own box only.
in vec2 v_uv;
out vec4 frag_color;

uniform sampler2D u_image;

void main() {
    frag_color = vec4(texture(u_image, v_uv).rgb, 1.0);
}
