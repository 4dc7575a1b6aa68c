// The `hunt` command line. Exit status: 0 success (a timeout is a
// result), 2 bad input or options (nothing written), 1 internal failure.
#pragma once

namespace hunt {

int hunt_main(int argc, char** argv);

}  // namespace hunt
