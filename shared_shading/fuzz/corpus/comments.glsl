// comment first
/* block
 #include "nope" */
#version 330 core
#include "c.glsl"  // trailing
void main() {}
//@file
//@file
//@file
int c;
