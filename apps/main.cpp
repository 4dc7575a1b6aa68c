#include "apps/cli.h"
#include "output/interrupts.h"

// The process is the command line's: its signals remove the live temporaries on the way out.
int main(int argc, char** argv) {
  hunt::install_cleanup_handlers();
  return hunt::hunt_main(argc, argv);
}
