# Sun position from date, time and place (NOAA algorithm).
skyglass_library(skyglass_sun STATIC solar_position.cpp)
target_link_libraries(skyglass_sun PUBLIC glm::glm)
