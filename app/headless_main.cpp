// headless_main.cpp: gltutor-headless, the OSMesa twin of gltutor (render, sweep, state).
#include "app/cli.h"

int main(int argc, char** argv) { return gt::run_cli(argc, argv); }
