#pragma once
// Visibility of SDK symbols. Plugins are built with hidden visibility; SDK types that
// cross the plugin boundary (interfaces, exceptions) are marked visible.
#if defined(FULLBACK_SDK_BUILDING)
#define FULLBACK_SDK_API __attribute__((visibility("default")))
#else
#define FULLBACK_SDK_API __attribute__((visibility("default")))
#endif
