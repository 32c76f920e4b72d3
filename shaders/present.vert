#version 330 core
// A fullscreen triangle from gl_VertexID (no vertex buffer: an empty VAO is bound). The
// presenter sets glViewport to the letterboxed rect, so the triangle covers exactly the image.
out vec2 v_uv;

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // (0,0) (2,0) (0,2)
    // CPU row 0 is the top of the image, GL's v = 0 is the bottom: flip v.
    v_uv = vec2(p.x, 1.0 - p.y);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
