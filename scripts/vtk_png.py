# What the render scripts share: a dataset drawn as its outer surface, and a scene written to a PNG by
# an off-screen window. VTK's own Python module (`apt-get install python3-vtk9`).
import vtk


def surface_actor(port):
    """An actor drawing the outer surface of the dataset at `port`, in one colour (no scalars)."""
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(port)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    return actor


def write_png(renderer, path, width, height):
    """Renders `renderer` off screen at width x height pixels into the PNG file `path`."""
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
