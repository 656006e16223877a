#include "viewer/overlay.hpp"

#include <algorithm>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include "core/error.hpp"
#include "viewer/swapchain.hpp"
#include "viewer/window.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vs::viewer {

namespace {

void checkImguiResult(VkResult result) {
    VK_CHECK(result);
}

VkRenderPass makeRenderPass(vk::Context& context, VkFormat format) {
    VkAttachmentDescription color{};
    color.format = format;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    // The frame graph hands the picture over in this layout and takes it back in it.
    color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    // The graph's barrier before made the display pass's writes visible to these accesses.
    VkSubpassDependency dependencies[2]{};
    dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[0].dstSubpass = 0;
    dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[0].dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].srcSubpass = 0;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &color;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    VkRenderPass pass = VK_NULL_HANDLE;
    VK_CHECK(vkCreateRenderPass(context.device(), &info, context.allocator(), &pass));
    return pass;
}

}  // namespace

Overlay::Overlay(vk::Context& context, Window& window, const Swapchain& swapchain,
                 uint32_t framesInFlight)
    : context_(context) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    // Installs ImGui's GLFW callbacks, which call the window's own (scroll) first.
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);

    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pool.maxSets = 16;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(context.device(), &pool, context.allocator(), &descriptors_));
    renderPass_ = makeRenderPass(context, swapchain.format());

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physicalDevice();
    info.Device = context.device();
    info.QueueFamily = context.queueFamily();
    info.Queue = context.queue();
    info.DescriptorPool = descriptors_;
    info.MinImageCount = std::max(swapchain.minImageCount(), 2u);
    // The backend cycles its vertex buffers over ImageCount frames: at least one more than
    // the frames in flight, so that none is rewritten while the GPU reads it.
    info.ImageCount = std::max(swapchain.imageCount(), framesInFlight + 1);
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.Allocator = context.allocator();
    info.CheckVkResultFn = checkImguiResult;
    if (!ImGui_ImplVulkan_Init(&info, renderPass_)) {
        fail("view: Dear ImGui's Vulkan backend did not start");
    }
    context.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
    vkDeviceWaitIdle(context_.device());
    for (const auto& [view, framebuffer] : framebuffers_) {
        vkDestroyFramebuffer(context_.device(), framebuffer, context_.allocator());
    }
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    vkDestroyRenderPass(context_.device(), renderPass_, context_.allocator());
    vkDestroyDescriptorPool(context_.device(), descriptors_, context_.allocator());
}

void Overlay::begin() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void Overlay::end() {
    ImGui::Render();
}

bool Overlay::wantsMouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}

bool Overlay::wantsKeyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}

void Overlay::swapchainChanged(const Swapchain& swapchain) {
    vkDeviceWaitIdle(context_.device());
    for (const auto& [view, framebuffer] : framebuffers_) {
        vkDestroyFramebuffer(context_.device(), framebuffer, context_.allocator());
    }
    framebuffers_.clear();
    ImGui_ImplVulkan_SetMinImageCount(std::max(swapchain.minImageCount(), 2u));
}

VkFramebuffer Overlay::framebufferFor(const fg::PhysicalImage& target) {
    auto found = framebuffers_.find(target.view);
    if (found != framebuffers_.end()) {
        return found->second;
    }
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = renderPass_;
    info.attachmentCount = 1;
    info.pAttachments = &target.view;
    info.width = target.desc.width;
    info.height = target.desc.height;
    info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFramebuffer(context_.device(), &info, context_.allocator(), &framebuffer));
    framebuffers_[target.view] = framebuffer;
    return framebuffer;
}

void Overlay::draw(VkCommandBuffer cmd, const fg::PhysicalImage& target) {
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_;
    begin.framebuffer = framebufferFor(target);
    begin.renderArea.extent = {target.desc.width, target.desc.height};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    vkCmdEndRenderPass(cmd);
}

}  // namespace vs::viewer
