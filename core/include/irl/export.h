// Visibility of the plugin API: the host and plugins build with -fvisibility=hidden,
// so the interface classes whose type information crosses the boundary are exported.
#pragma once

#define IRL_API __attribute__((visibility("default")))
