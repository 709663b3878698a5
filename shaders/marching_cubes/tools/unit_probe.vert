#version 430
// Q7's probe: the size of the texture bound on one texture unit, for one target, read with
// textureSize while a pass's bindings are in place.  THREE_D 1: the unit's 3D target, read
// through a sampler3D; THREE_D 0: its 2D target, read through an isampler2D.  Captured by
// transform feedback, one vertex per probe.
#if THREE_D
uniform sampler3D probe;
#else
uniform isampler2D probe;
#endif
out ivec3 size;

void main() {
#if THREE_D
    size = textureSize(probe, 0);
#else
    size = ivec3(textureSize(probe, 0), 0);
#endif
    gl_Position = vec4(0.0);
}
