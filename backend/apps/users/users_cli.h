// attendant-users: list, show, enroll (from a simulated enrollment
// session), remove, export, import and retrain the users of an enrollment
// store.
#pragma once

namespace attendant {

// Exit codes: 0 success, 2 usage or input error (unknown user, bad or
// foreign file, store missing; message on stderr), 3 internal failure.
int runUsersApp(int argc, char** argv);

}  // namespace attendant
