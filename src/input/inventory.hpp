// What SDL sees connected, for `iwdsim devices` (docs/input.md, Making a map): each joystick's
// name, GUID, counts, haptics and game-controller mapping, and its live values in one line.
#pragma once

#include <SDL.h>

#include <string>
#include <vector>

namespace iwdsim::input {

/// One joystick or game controller as SDL reports it.
struct DeviceInfo {
  int index = 0;  ///< SDL joystick index
  std::string name;
  std::string guid;  ///< SDL's GUID string (what a game-controller mapping is keyed by)
  std::string type;  ///< "wheel", "game controller", "joystick", …
  int axes = 0, buttons = 0, hats = 0;
  bool haptic = false;   ///< has force feedback (SDL's haptic API can open it)
  bool mapping = false;  ///< SDL has a game-controller mapping for it
  bool is_virtual = false;
  std::vector<std::string> inputs;  ///< the `--input` names that would drive with it
};

/// Every connected joystick (each is opened briefly to count its axes, buttons and hats).
std::vector<DeviceInfo> list_devices();
/// Two lines: "#I NAME" and the details, indented.
std::string describe(const DeviceInfo& d);

/// The live values of an open joystick: "#I a: +123 -32768 … b: 0 3 h: c" (axes raw in
/// order, buttons that are down, hats as c/u/r/d/l/ru/rd/lu/ld).
std::string live_values(int index, SDL_Joystick* j);

}  // namespace iwdsim::input
