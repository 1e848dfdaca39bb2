// Key codes in ImGui's io.KeysDown[]: the GLFW backend stores GLFW's key codes there, and
// scripted input injects the same codes, so shortcuts work the same in both.
#pragma once

namespace shadelab::keys {

constexpr int kSpace = 32;
constexpr int kEscape = 256;
constexpr int kTab = 258;
constexpr int kRight = 262;
constexpr int kLeft = 263;
constexpr int kPageUp = 266;
constexpr int kPageDown = 267;
constexpr int kF1 = 290;
constexpr int kF12 = 301;
constexpr int kSlash = 47;  // '?' is shift + slash on most layouts
constexpr int letter(char c) { return c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c; }  // GLFW: ASCII upper case
constexpr int digit(char c) { return c; }                                          // GLFW: ASCII

}  // namespace shadelab::keys
