#pragma once
// The message of the SceneError that parsing a scene text raises (as file "t.json"), and
// EXPECT_ERROR(text, parts...): every part occurs in it. Shared by the loader's error tests.
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace orienteer::test {

inline std::string sceneErrorOf(const std::string& text) {
    try {
        mapmakers::parseScene(text, "t.json");
    } catch (const mapmakers::SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace orienteer::test

#define EXPECT_ERROR(text, ...)                                                                    \
    do {                                                                                           \
        const std::string msg = orienteer::test::sceneErrorOf(text);                               \
        for (const char* part : {__VA_ARGS__})                                                     \
            EXPECT_NE(msg.find(part), std::string::npos)                                           \
                << "message: " << msg << "\nlacks: " << part;                                      \
    } while (0)
