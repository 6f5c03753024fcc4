# A linear predictor whose weights come from a text file named in its parameters: switching
# models is a one-line TOML edit, no rebuild.
fullback_add_plugin(linear KIND predictor SOURCES linear_predictor.cpp)
