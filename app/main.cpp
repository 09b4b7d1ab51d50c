// main.cpp: gltutor, the windowed tutor (GLFW + libGL) and its command line.
#include "app/cli.h"

int main(int argc, char** argv) { return gt::run_cli(argc, argv); }
