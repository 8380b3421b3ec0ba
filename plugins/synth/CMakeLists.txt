# synth.body: a built-in synthetic CAESAR-like body (the generator itself lives in
# plugins/common/hk_synth_body.c so tests can call it without the host).
hanimkit_add_plugin(hanimkit_synth SOURCES synth.c LIBRARIES hk_common)
