# SPDX-License-Identifier: GPL-3.0-or-later
# The example of the README, built in the tree too (the install test builds
# it again against the installed pkg-config file).
executable('modes_i0', 'modes_i0.c', dependencies : [ridecomfort_dep])
