#version 450
#include "/dev/zero"
#include
#include "unterminated
#include ""
