#version 450
// The fragment stage of a depth-only pass (engine/passes/camera, engine/passes/shadow_map): the
// depth test and write are the whole pass; nothing is shaded.

void main() {}
