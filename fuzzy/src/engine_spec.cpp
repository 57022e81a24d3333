// engine_spec
