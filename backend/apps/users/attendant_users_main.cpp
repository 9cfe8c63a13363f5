#include "backend/apps/users/users_cli.h"

int main(int argc, char** argv) { return attendant::runUsersApp(argc, argv); }
