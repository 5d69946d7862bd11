# render/: owned by the renderer (issue 5)
