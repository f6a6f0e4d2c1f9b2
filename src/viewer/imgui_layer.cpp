#include "viewer/imgui_layer.h"

#include "gpu/check.h"
#include "gpu/commands.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <array>
#include <stdexcept>

namespace vkphong::viewer {
namespace {

void checkResult(VkResult result) {
    if (result != VK_SUCCESS) throw gpu::VulkanError("ImGui Vulkan backend", result);
}

UniqueRenderPass makeRenderPass(VkDevice device, VkFormat format) {
    VkAttachmentDescription color{};
    color.format = format;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // the 3D frame is already there
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;  // FrameComposer moves it on
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    // FrameComposer's barrier has made the copied frame visible to colour attachment
    // access; this orders the panel's blending after it within the pass.
    VkSubpassDependency dependency{};
    dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
    dependency.dstSubpass = 0;
    dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &color;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 1;
    info.pDependencies = &dependency;
    VkRenderPass pass;
    VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
    return UniqueRenderPass(device, pass);
}

gpu::UniqueDescriptorPool makeImguiPool(VkDevice device) {
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    info.maxSets = 16;
    info.poolSizeCount = 1;
    info.pPoolSizes = &size;
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device, &info, nullptr, &pool));
    return gpu::UniqueDescriptorPool(device, pool);
}

}  // namespace

ImguiLayer::ImguiLayer(VkInstance instance, const gpu::Device& device, const platform::Window& window,
                       const platform::Swapchain& swapchain)
    : device_(device), pool_(makeImguiPool(device.get())), renderPass_(makeRenderPass(device.get(), swapchain.format())) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written next to the user's files
    ImGui::StyleColorsDark();
    // Installs ImGui's GLFW callbacks, chaining to the viewer's (installed before).
    ImGui_ImplGlfw_InitForVulkan(window.get(), true);

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = instance;
    info.PhysicalDevice = device.physical();
    info.Device = device.get();
    info.QueueFamily = device.queueFamily();
    info.Queue = device.queue();
    info.DescriptorPool = pool_.get();
    info.MinImageCount = swapchain.minImageCount();
    info.ImageCount = static_cast<uint32_t>(swapchain.images().size());
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkResult;
    if (!ImGui_ImplVulkan_Init(&info, renderPass_.get())) throw std::runtime_error("cannot start ImGui's Vulkan backend");
    uploadFonts();
    createFramebuffers(swapchain);
}

ImguiLayer::~ImguiLayer() {
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImguiLayer::uploadFonts() {
    gpu::UniqueCommandPool pool = gpu::makeCommandPool(device_);
    VkCommandBuffer cmd = gpu::allocateCommandBuffer(device_.get(), pool.get());
    gpu::beginCommands(cmd);
    ImGui_ImplVulkan_CreateFontsTexture(cmd);
    gpu::endCommands(cmd);
    gpu::submitAndWait(device_, cmd);
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

void ImguiLayer::createFramebuffers(const platform::Swapchain& swapchain) {
    framebuffers_.clear();
    for (const gpu::UniqueImageView& view : swapchain.views()) {
        const VkImageView attachment = view.get();
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = renderPass_.get();
        info.attachmentCount = 1;
        info.pAttachments = &attachment;
        info.width = swapchain.extent().width;
        info.height = swapchain.extent().height;
        info.layers = 1;
        VkFramebuffer framebuffer;
        VK_CHECK(vkCreateFramebuffer(device_.get(), &info, nullptr, &framebuffer));
        framebuffers_.emplace_back(device_.get(), framebuffer);
    }
}

void ImguiLayer::onSwapchainRecreated(const platform::Swapchain& swapchain) {
    ImGui_ImplVulkan_SetMinImageCount(swapchain.minImageCount());
    createFramebuffers(swapchain);
}

void ImguiLayer::newFrame() {
    if (!live_) {  // what came while idle, as each frame's end cleared it then
        ImGuiIO& io = ImGui::GetIO();
        io.ClearInputCharacters();
        io.MouseWheel = io.MouseWheelH = 0.0f;
    }
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    open_ = live_ = true;
}

void ImguiLayer::cancelFrame() {
    if (open_) ImGui::EndFrame();
    open_ = false;
}

void ImguiLayer::idle() {
    cancelFrame();
    live_ = false;
}

void ImguiLayer::record(VkCommandBuffer cmd, uint32_t image, VkExtent2D extent) {
    ImGui::Render();
    open_ = false;
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_.get();
    begin.framebuffer = framebuffers_.at(image).get();
    begin.renderArea = {{0, 0}, extent};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    vkCmdEndRenderPass(cmd);
}

bool ImguiLayer::wantsMouse() const { return live_ && ImGui::GetIO().WantCaptureMouse; }
bool ImguiLayer::typing() const { return live_ && ImGui::GetIO().WantTextInput; }

}  // namespace vkphong::viewer
