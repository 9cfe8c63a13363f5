#SLAMMOT 's mapping in the pipeline (the shopping robot' s laser).
attendant_module(attendant_perception_slammot_stage SOURCES slam_stage.cpp DEPENDS
                     attendant_perception_slammot attendant_runtime_base)
