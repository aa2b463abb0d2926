# The interactive window: X11 shows what the OSMesa renderer draws. The
# camera controls, keys, pacing and overlay text are pure and tested without X.
hopsim_library(hopsim_window SOURCES camera_control.cpp window_keys.cpp command_keys.cpp realtime_pacer.cpp window_overlay.cpp
  x11_window.cpp window_session.cpp window_observer.cpp
  LINK hopsim_run hopsim_render X11::X11)
