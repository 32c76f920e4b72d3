#version 330 core
// Samples the CPU image; the texture uses NEAREST filtering, so at 1:1 every output pixel is
// exactly one image pixel. With a selection mask (one byte per image pixel), the selected
// object is tinted and outlined two pixels wide just outside its silhouette.
in vec2 v_uv;
out vec4 frag_color;

uniform sampler2D u_image;
uniform sampler2D u_mask;
uniform int u_has_mask;

const vec3 kSelection = vec3(1.0, 0.62, 0.12);

void main() {
    vec3 color = texture(u_image, v_uv).rgb;
    if (u_has_mask != 0) {
        ivec2 size = textureSize(u_mask, 0);
        ivec2 p = clamp(ivec2(v_uv * vec2(size)), ivec2(0), size - 1);
        bool inside = texelFetch(u_mask, p, 0).r > 0.5;
        bool near = false;
        for (int dy = -2; dy <= 2; ++dy) {
            for (int dx = -2; dx <= 2; ++dx) {
                ivec2 q = clamp(p + ivec2(dx, dy), ivec2(0), size - 1);
                near = near || texelFetch(u_mask, q, 0).r > 0.5;
            }
        }
        if (inside) {
            color = mix(color, kSelection, 0.25);
        } else if (near) {
            color = kSelection;
        }
    }
    frag_color = vec4(color, 1.0);
}
