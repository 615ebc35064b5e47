"""imphoton for VTK pipelines: physically based luminance images (cd/m²), the sun and sky
of a site and a moment, glare and contrast metrics, HUD studies.

    from imphoton import (vtkImphotonRenderer, vtkImphotonSun, vtkImphotonGlare,
                          vtkImphotonContrast, vtkImphotonStudy)
"""
from .ImphotonFilters import *  # noqa: F401,F403
