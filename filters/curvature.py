"""placeholder"""
def curvature_directions(mesh): raise NotImplementedError
