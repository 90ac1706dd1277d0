# The colour table of the robots' perception (agents/perception/tacit/perception/colour_table.hpp):
# HSV boxes on OpenCV's scale (hue 0..179 = degrees / 2, saturation and value 0..255). The
# first class that holds a colour wins; anything else is unclassified. Tuned to the sim's
# camera (sim_bridge/camera/tacit/camera/renderer.hpp, Palette) with its noise and blur.
# The perception needs orange (ball), robot (the dark bodies), and every colour the field's
# landmarks are painted in (pink, yellow, blue); white tells a goal's post by the wall beside
# it, and green and white are what a robot stands on; both are also kept for the viewer.
classes:
  - {name: robot, value: [0, 85]}
  - {name: white, saturation: [0, 60], value: [170, 255]}
  - {name: orange, hue: [5, 19], saturation: [130, 255], value: [110, 255]}
  - {name: yellow, hue: [23, 38], saturation: [130, 255], value: [110, 255]}
  - {name: green, hue: [45, 85], saturation: [80, 255], value: [50, 255]}
  - {name: blue, hue: [92, 114], saturation: [130, 255], value: [90, 255]}
  - {name: pink, hue: [148, 172], saturation: [110, 255], value: [130, 255]}
