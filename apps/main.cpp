#include "apps/cli.h"

int main(int argc, char** argv) { return hunt::hunt_main(argc, argv); }
