return {
  version = "1.10",
  luaversion = "5.1",
  tiledversion = "1.10.2",
  class = "",
  orientation = "orthogonal",
  renderorder = "right-down",
  width = 30,
  height = 20,
  tilewidth = 16,
  tileheight = 16,
  nextlayerid = 7,
  nextobjectid = 8,
  properties = {},
  tilesets = {},
  layers = {
    {
      type = "objectgroup",
      draworder = "topdown",
      id = 2,
      name = "Paths",
      class = "",
      visible = true,
      opacity = 1,
      offsetx = 0,
      offsety = 0,
      parallaxx = 1,
      parallaxy = 1,
      properties = {},
      objects = {
        {
          id = 3,
          name = "river",
          type = "",
          shape = "polyline",
          x = 32,
          y = 96,
          width = 0,
          height = 0,
          rotation = 0,
          visible = true,
          polyline = {
            { x = 0, y = 0 },
            { x = 64, y = -16 },
            { x = 128, y = 32 },
            { x = 208, y = 8.5 }
          },
          properties = {}
        },
        {
          id = 4,
          name = "spawn",
          type = "",
          shape = "rectangle",
          x = 10,
          y = 10,
          width = 32,
          height = 32,
          rotation = 0,
          visible = true,
          properties = {}
        }
      }
    },
    {
      type = "group",
      id = 5,
      name = "Group \"A\"",
      visible = true,
      opacity = 1,
      layers = {
        {
          type = "objectgroup",
          draworder = "topdown",
          id = 6,
          name = "Nested",
          visible = true,
          opacity = 1,
          properties = {},
          objects = {
            {
              id = 7,
              name = "pond",
              type = "water",
              shape = "polygon",
              x = 300,
              y = 200,
              width = 0,
              height = 0,
              rotation = 90,
              visible = true,
              polygon = {
                { x = 0, y = 0 },
                { x = 40, y = 0 },
                { x = 40, y = 30 },
                { x = 0, y = 30 }
              },
              properties = {
                ["depth"] = 1.5
              }
            }
          }
        }
      }
    }
  }
}
