#version 330 core
// The image with the selection overlay: the selected object outlined two pixels wide just outside
// its silhouette, and tinted only while the pointer is over it (u_tint), so that its own colour
// shows true while it is edited. u_overlay holds one class per image pixel, worked out on the
// CPU when the selection changes (app/present/selection_overlay.h): 1.0 inside, 0.5 outline,
// 0.0 neither. The presenter draws this only within the overlay's box (a scissor rect).
in vec2 v_uv;
out vec4 frag_color;

uniform sampler2D u_image;
uniform sampler2D u_overlay;
uniform int u_tint;

const vec3 kSelection = vec3(1.0, 0.62, 0.12);

void main() {
    vec3 color = texture(u_image, v_uv).rgb;
    ivec2 size = textureSize(u_overlay, 0);
    ivec2 p = clamp(ivec2(v_uv * vec2(size)), ivec2(0), size - 1);
    float overlay = texelFetch(u_overlay, p, 0).r;
    if (overlay > 0.75) {
        if (u_tint != 0) color = mix(color, kSelection, 0.25);
    } else if (overlay > 0.25) {
        color = kSelection;
    }
    frag_color = vec4(color, 1.0);
}
