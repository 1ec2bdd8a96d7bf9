// Precompiled for every ves_render source: OSG headers are slow to parse.
#include <osg/Camera>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/GraphicsContext>
#include <osg/Group>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/StateSet>
#include <osgDB/WriteFile>
#include <osgShadow/ShadowMap>
#include <osgShadow/ShadowedScene>
#include <osgText/Text>
#include <osgViewer/Viewer>
